// SPDX-License-Identifier: Apache-2.0
// A SolveControl for a solve that runs with the GIL released: Ctrl-C and the user's progress
// callback reach the solver, and a Python exception raised by either ends the solve and
// propagates once the GIL is back.
#pragma once

#include <pybind11/pybind11.h>

#include <chrono>
#include <optional>
#include <stop_token>

#include "ghpf/error.hpp"

#include "ghpf/solver/solver.hpp"

namespace ghpf::python {

namespace py = pybind11;

class SolveGuard {
 public:
  /// With the GIL held. `progress` is None or a callable(iteration, relative_residual).
  explicit SolveGuard(py::object progress);
  SolveGuard(const SolveGuard&) = delete;
  SolveGuard& operator=(const SolveGuard&) = delete;
  ~SolveGuard();

  /// For the solver; its callbacks run without the GIL and take it briefly.
  const SolveControl& control() const { return control_; }

  /// With the GIL held, after the solve (returned or threw): raises the Python exception that
  /// stopped it (KeyboardInterrupt for Ctrl-C, or what the progress callback raised), if any.
  void raise_pending();

 private:
  void on_progress(int iteration, double relative_residual);

  py::object progress_;
  bool main_thread_ = false;  // only the main thread may run Python's signal handlers
  std::chrono::steady_clock::time_point last_signal_check_;
  std::optional<py::error_already_set> error_;
  std::stop_source stop_;
  SolveControl control_;
};

/// Runs `work(control)` with the GIL released under `guard`; a Python exception that stopped it
/// wins over the solver's own error.
template <class Work>
auto guarded(SolveGuard& guard, Work&& work) {
  try {
    auto result = [&] {
      py::gil_scoped_release release;
      return work(guard.control());
    }();
    guard.raise_pending();
    return result;
  } catch (const Error&) {
    guard.raise_pending();
    throw;
  }
}

}  // namespace ghpf::python
