// SPDX-License-Identifier: Apache-2.0
// Internal header: the solvers behind make_solver.
#pragma once

#include "ghpf/solver/solver.hpp"

namespace ghpf::detail {

class JacobiCgSolver final : public LinearSolver {
 public:
  std::string_view name() const override { return "cg"; }
  SolveReport solve(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const SolverParams& params, const SolveControl& control) override;
};

class MultigridCgSolver final : public LinearSolver {
 public:
  std::string_view name() const override { return "mg"; }
  SolveReport solve(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const SolverParams& params, const SolveControl& control) override;
};

}  // namespace ghpf::detail

#include <memory>

#include "solver/pcg.hpp"

namespace ghpf::detail {

/// The preconditioner of "mg" (one K-cycle of aggregation multigrid) on its own, for solvers
/// that precondition another operator with it (the biharmonic setting). Keeps a reference to
/// `a`, which must outlive it.
std::unique_ptr<Preconditioner> make_multigrid_preconditioner(const StencilSystem& a);

}  // namespace ghpf::detail
