// SPDX-License-Identifier: Apache-2.0
#include "solve_guard.hpp"

namespace ghpf::python {
namespace {

// Without a progress callback the GIL is taken at most this often to look for Ctrl-C: quick
// enough for a person, and other Python threads lose at most one GIL hand-over per interval.
constexpr std::chrono::milliseconds kSignalCheckInterval{50};

bool on_main_thread() {
  py::module_ threading = py::module_::import("threading");
  const py::object main_ident = threading.attr("main_thread")().attr("ident");
  return main_ident.equal(threading.attr("get_ident")());
}

}  // namespace

SolveGuard::SolveGuard(py::object progress)
    : progress_(std::move(progress)),
      main_thread_(on_main_thread()),
      last_signal_check_(std::chrono::steady_clock::now()) {
  if (progress_.is_none()) progress_ = py::object();
  control_.stop = stop_.get_token();
  if (progress_ || main_thread_) {
    control_.progress = [this](int iteration, double residual) {
      on_progress(iteration, residual);
    };
  }
}

SolveGuard::~SolveGuard() = default;

void SolveGuard::on_progress(int iteration, double relative_residual) {
  if (error_) return;  // already stopping
  if (!progress_) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_signal_check_ < kSignalCheckInterval) return;
    last_signal_check_ = now;
  }
  py::gil_scoped_acquire gil;
  try {
    if (progress_) progress_(iteration, relative_residual);
    if (main_thread_ && PyErr_CheckSignals() != 0) throw py::error_already_set();
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
    stop_.request_stop();
  }
}

void SolveGuard::raise_pending() {
  if (error_) {
    py::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }
}

}  // namespace ghpf::python
