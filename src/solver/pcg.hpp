// SPDX-License-Identifier: Apache-2.0
// Flexible preconditioned conjugate gradients shared by the solvers (internal header).
#pragma once

#include <functional>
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
/// `preconditioner` builds M (timed as setup_seconds, not in solve_seconds) only when the
/// initial guess misses the tolerance: a warm start after a change too small to matter costs
/// one residual, no setup. `threads`, if given, decides the thread count again before every
/// iteration.
SolveReport run_pcg(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const std::function<Preconditioner&()>& preconditioner,
                    const SolverParams& params, const SolveControl& control,
                    std::string_view solver_name, int default_max_iterations,
                    SolveThreads* threads = nullptr);

double dot(std::span<const double> a, std::span<const double> b);

/// y = A x (as `apply`) and returns x.y from the same pass, summed in dot's order (the same
/// bits as apply followed by dot).
double apply_dot(const StencilSystem& a, std::span<const double> x, std::span<double> y);

/// Runs run_pcg with the preconditioner M built from A, on the thread count SolveThreads
/// decides.
template <class M>
SolveReport solve_preconditioned(const StencilSystem& a, std::span<const double> b,
                                 std::span<double> x, const SolverParams& params,
                                 const SolveControl& control, std::string_view solver_name,
                                 int default_max_iterations) {
  SolveThreads threads(a.size(), params.threads);
  std::optional<M> m;
  SolveReport report = run_pcg(
      a, b, x, [&]() -> Preconditioner& { return m.emplace(a); }, params, control, solver_name,
      default_max_iterations, &threads);
  report.threads = threads.threads();
  return report;
}

}  // namespace ghpf::detail
