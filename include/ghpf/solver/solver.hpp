// SPDX-License-Identifier: Apache-2.0
// The one boundary every linear solver of ghpf sits behind (AMGCL-style: pick by name).
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "ghpf/solver/stencil.hpp"

namespace ghpf {

/// Stopping rule: ||b - A x|| <= max(rel_tol * ||b||, abs_tol), or max_iterations.
struct SolverParams {
  double rel_tol = 1e-10;  ///< relative residual, default 1e-10 (docs/solver.md)
  double abs_tol = 0.0;    ///< absolute residual floor
  int max_iterations = 0;  ///< 0 = the solver's own default
  /// OpenMP threads of the solve. 0 (default): OpenMP's count (OMP_NUM_THREADS), cut to one
  /// thread for a small problem or when other runnable threads leave no core free, unless
  /// OMP_NUM_THREADS is set, which is obeyed as it is (docs/solver.md, "Threads and load").
  /// n > 0: exactly n. Bit-identical results need a fixed count (docs/reliability.md).
  int threads = 0;
};

/// Progress (iteration, relative residual) and cancellation. The library never prints.
struct SolveControl {
  std::function<void(int, double)> progress;
  std::stop_token stop;
};

/// What a solve did. Residuals are Euclidean norms over the unknowns.
struct SolveReport {
  std::string solver;
  int iterations = 0;
  double initial_residual = 0.0;
  double final_residual = 0.0;
  double relative_residual = 0.0;  ///< final_residual / ||b||
  bool converged = false;
  int threads = 1;  ///< OpenMP threads the solve ran on (SolverParams::threads)
  double setup_seconds = 0.0;
  double solve_seconds = 0.0;
};

/// Solves A x = b from the initial guess in x (warm start). Throws Error(kCancelled) when the
/// stop token fires; returns converged = false when max_iterations is reached.
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual std::string_view name() const = 0;
  virtual SolveReport solve(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                            const SolverParams& params, const SolveControl& control) = 0;
};

/// Solver by name: "mg" (aggregation-multigrid preconditioned CG, the default) or "cg" (Jacobi
/// preconditioned CG, the simple reference), and "hypre-pfmg" / "hypre-boomeramg" when built
/// with hypre. All take 2D (nz == 1) and 3D systems. Throws Error(kUsage) for an
/// unknown name.
std::unique_ptr<LinearSolver> make_solver(std::string_view name);

/// Names accepted by make_solver.
std::vector<std::string> solver_names();

}  // namespace ghpf
