// SPDX-License-Identifier: Apache-2.0
// Flexible preconditioned conjugate gradients shared by the solvers (internal header).
#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <string_view>

#include "ghpf/solver/solver.hpp"
#include "ghpf/solver/stencil.hpp"
#include "solver/solve_threads.hpp"

namespace ghpf::detail {

/// z = M^-1 r over the unknowns; must leave z = 0 elsewhere. May be nonlinear (a K-cycle),
/// which is why the outer iteration is the flexible (Polak-Ribiere) form of CG.
class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  virtual void apply(std::span<const double> r, std::span<double> z) = 0;
};

/// Runs flexible PCG from the x given. The stopping test uses the true residual b - A x
/// (recomputed when the recurrence claims convergence), so the reported residual is honest.
/// `threads`, if given, decides the thread count again before every iteration.
SolveReport run_pcg(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    Preconditioner& m, const SolverParams& params, const SolveControl& control,
                    std::string_view solver_name, int default_max_iterations,
                    SolveThreads* threads = nullptr);

double dot(std::span<const double> a, std::span<const double> b);

/// The report of a solve that needs no iteration: the initial guess x already meets the
/// tolerance (a warm start after a change too small to matter); nullopt otherwise. One
/// residual evaluation.
std::optional<SolveReport> converged_at_start(const StencilSystem& a, std::span<const double> b,
                                              std::span<const double> x, const SolverParams& params,
                                              std::string_view solver_name);

/// Builds the preconditioner M from A (timed as setup), then runs run_pcg with it, both on the
/// thread count SolveThreads decides; neither when the initial guess already meets the
/// tolerance.
template <class M>
SolveReport solve_preconditioned(const StencilSystem& a, std::span<const double> b,
                                 std::span<double> x, const SolverParams& params,
                                 const SolveControl& control, std::string_view solver_name,
                                 int default_max_iterations) {
  SolveThreads threads(a.size(), params.threads);
  if (std::optional<SolveReport> done = converged_at_start(a, b, x, params, solver_name)) {
    done->threads = threads.threads();
    return *done;
  }
  const auto t0 = std::chrono::steady_clock::now();
  M m(a);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SolveReport report =
      run_pcg(a, b, x, m, params, control, solver_name, default_max_iterations, &threads);
  report.setup_seconds = setup;
  report.threads = threads.threads();
  return report;
}

}  // namespace ghpf::detail
