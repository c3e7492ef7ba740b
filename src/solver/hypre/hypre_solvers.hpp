// SPDX-License-Identifier: Apache-2.0
// Internal header: the hypre backend behind make_solver (built when GHPF_HAVE_HYPRE).
#pragma once

#include "ghpf/solver/solver.hpp"

namespace ghpf::detail {

/// hypre's PCG preconditioned by one PFMG V-cycle (semicoarsening structured multigrid) through
/// the Struct interface: every cell is a grid point; cells that are not unknowns become identity
/// rows with zero right-hand side, which decouple from the rest (their faces are 0).
class HyprePfmgCgSolver final : public LinearSolver {
 public:
  std::string_view name() const override { return "hypre-pfmg"; }
  SolveReport solve(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const SolverParams& params, const SolveControl& control) override;
};

/// hypre's PCG preconditioned by one BoomerAMG V-cycle (classical AMG) through the IJ/ParCSR
/// interface: only the unknowns are rows.
class HypreBoomerAmgCgSolver final : public LinearSolver {
 public:
  std::string_view name() const override { return "hypre-boomeramg"; }
  SolveReport solve(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const SolverParams& params, const SolveControl& control) override;
};

/// Iteration limit when SolverParams::max_iterations is 0.
inline constexpr int kHypreDefaultMaxIterations = 1000;

}  // namespace ghpf::detail
