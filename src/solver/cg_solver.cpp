// SPDX-License-Identifier: Apache-2.0
// Jacobi-preconditioned CG: the simple, obviously correct reference solver.
#include "solver/solvers.hpp"

#include <vector>

#include "solver/parallel_threshold.hpp"
#include "solver/pcg.hpp"

namespace ghpf::detail {

namespace {

class JacobiPreconditioner final : public Preconditioner {
 public:
  explicit JacobiPreconditioner(const StencilSystem& a) : inv_diag_(a.size(), 0.0) {
    for (std::size_t c = 0; c < a.size(); ++c) {
      const double d = a.unknown[c] ? a.diagonal(c) : 0.0;
      inv_diag_[c] = d > 0.0 ? 1.0 / d : 0.0;
    }
  }
  void apply(std::span<const double> r, std::span<double> z) override {
    const std::size_t n = inv_diag_.size();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t k = 0; k < n; ++k) z[k] = r[k] * inv_diag_[k];
  }

 private:
  std::vector<double> inv_diag_;
};

}  // namespace

SolveReport JacobiCgSolver::solve(const StencilSystem& a, std::span<const double> b,
                                  std::span<double> x, const SolverParams& params,
                                  const SolveControl& control) {
  // CG on the 5/7-point operator needs O(n) iterations on an n x n (x n) grid; allow plenty.
  const int default_max = 20 * (a.nx + a.ny + a.nz) + 1000;
  return solve_preconditioned<JacobiPreconditioner>(a, b, x, params, control, name(), default_max);
}

}  // namespace ghpf::detail
