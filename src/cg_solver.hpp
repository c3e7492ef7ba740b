// SPDX-License-Identifier: Apache-2.0
// Internal header: the solvers behind make_solver.
#pragma once

#include "ghpf/solver.hpp"

namespace ghpf::detail {

class JacobiCgSolver final : public LinearSolver {
 public:
  std::string_view name() const override { return "cg"; }
  SolveReport solve(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const SolverParams& params, const SolveControl& control) override;
};

class CsrMultigridCgSolver final : public LinearSolver {
 public:
  std::string_view name() const override { return "mg-csr"; }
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
