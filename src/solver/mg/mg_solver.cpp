// SPDX-License-Identifier: Apache-2.0
// Aggregation multigrid preconditioned flexible CG for the GHPF operator ("mg", the default).
//
// Finest level: structured (mg_fine_level.hpp), single precision, red-black Gauss-Seidel on
// both cores. Coarse levels: CSR in single precision (mg_levels.hpp). Aggregates grow inside
// the 2 x 2 (x 2) blocks of the level below across couplings both sides find strong; weak
// loners are eliminated exactly instead (mg_galerkin.hpp). Coarse problems are solved by up to
// two steps of flexible CG preconditioned by the next level (Notay's K-cycle), on every level;
// the outer iteration is flexible CG in double precision (pcg.cpp), so the float hierarchy only
// shapes the search directions, never the accuracy of the answer.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "ghpf/error.hpp"
#include "solver/mg/fine_level.hpp"
#include "solver/mg/levels.hpp"
#include "solver/ordered_sum.hpp"
#include "solver/parallel_threshold.hpp"
#include "solver/pcg.hpp"
#include "solver/solvers.hpp"

namespace ghpf::detail {

namespace {

constexpr std::size_t kCoarsestSize = 300;  // solved directly (dense Cholesky)
constexpr double kKcycleTolerance = 0.25;   // skip the second Krylov step below this ratio
constexpr double kStalled = 0.9;            // coarse/fine size ratio that counts as no progress
// Coarse/fine size ratio above which the K-cycle's 2^l visits of level l outgrow its shrinking:
// the level is coarsened by double pairwise aggregation instead, if that shrinks it more.
constexpr double kSlow = 0.5;
constexpr int kMaxLevels = 40;

double dot(std::span<const float> a, std::span<const float> b) {
  const std::size_t n = a.size();
  return ordered_sums<1>(n, n > kParallelMin, [&](std::size_t k, std::array<double, 1>& acc) {
    acc[0] += static_cast<double>(a[k]) * b[k];
  })[0];
}

class AggregationMultigrid final : public Preconditioner {
 public:
  explicit AggregationMultigrid(const StencilSystem& s) : fine_(s) {
    if (fine_.aggregate_count() == 0) return;  // every unknown eliminated: smoothing is exact
    levels_.push_back(fine_.coarse_level(s));
    levels_.back().prepare();
    while (levels_.back().n > kCoarsestSize && static_cast<int>(levels_.size()) < kMaxLevels) {
      mg::Level& f = levels_.back();
      std::size_t nc = mg::aggregate(f, false);
      const bool similar = nc > kStalled * static_cast<double>(f.n);
      if (similar) nc = mg::aggregate(f, true);
      std::optional<mg::Level> c;
      if (nc > kSlow * static_cast<double>(f.n)) c = double_pairwise(f, nc, similar);
      if (!c) {
        if (nc == 0 || nc > kStalled * static_cast<double>(f.n)) break;
        c = mg::coarsen(f, nc);
      }
      c->prepare();
      levels_.push_back(std::move(*c));
    }
    levels_.back().aggregate.clear();
    // Where coarsening stalls above the dense size (not met on the benchmark maps), the
    // coarsest level is solved iteratively instead.
    if (levels_.back().n <= kCoarsestSize) coarsest_.factor(levels_.back());
    // What only the setup needed (the geometric blocks for the next aggregation, the diagonals
    // for the Cholesky factor) is freed before the iterations, which add the outer CG's vectors.
    for (mg::Level& l : levels_) {
      l.bx = {};
      l.by = {};
      l.bz = {};
      l.diag = {};
    }
  }

  // Two rounds of pairwise aggregation of f (f.aggregate composed to map f straight to the
  // result), kept only if they shrink the level more than the block aggregation's nc did;
  // otherwise f.aggregate is restored for nc.
  static std::optional<mg::Level> double_pairwise(mg::Level& f, std::size_t nc, bool similar) {
    const std::size_t n1 = mg::pair(f);
    mg::Level mid = mg::coarsen(f, n1);
    const std::size_t n2 = mg::pair(mid);
    if (n2 >= nc) {
      mg::aggregate(f, similar);
      return std::nullopt;
    }
    mg::Level c = mg::coarsen(mid, n2);
    for (auto& a : f.aggregate) a = mid.aggregate[a];
    mg::index_members(f, n2);  // f's members for the composed aggregation
    return c;
  }

  void apply(std::span<const double> r, std::span<double> z) override {
    fine_.presmooth(r);
    if (!levels_.empty()) {
      mg::Level& c = levels_.front();
      fine_.restrict_residual(c.rhs);
      coarse_solve(0);
      fine_.prolong_add(c.sol);
    }
    fine_.postsmooth(z);
  }

 private:
  // x = B_l b on coarse level l: forward Gauss-Seidel, coarse correction, backward sweep.
  void cycle(std::size_t lv, std::span<const float> b, std::span<float> x) {
    mg::Level& l = levels_[lv];
    mg::Level& c = levels_[lv + 1];
    mg::smooth_from_zero(l, b, x, l.r);
    mg::restrict_to(l, l.r, c.rhs);
    coarse_solve(lv + 1);
    mg::prolong_add(l, c.sol, x);
    mg::gauss_seidel(l, b, x, false);
  }

  // Approximately solves level lv's problem rhs -> sol (K-cycle: two flexible CG steps).
  void coarse_solve(std::size_t lv) {
    mg::Level& l = levels_[lv];
    if (lv + 1 == levels_.size()) {
      if (l.n <= kCoarsestSize) {
        coarsest_.solve(l.rhs, l.sol);
      } else {
        iterate_coarsest(l);
      }
      return;
    }
    const std::size_t n = l.n;
    cycle(lv, l.rhs, l.c1);
    // v1 = A c1 with c1.v1 and c1.rhs from the same pass over the matrix.
    const std::array<double, 3> d1 = mg::multiply_dot(l, l.c1, l.v1, l.rhs, {});
    const double rho1 = d1[0];
    const double alpha1 = d1[1];
    if (!(rho1 > 0.0)) {
      std::fill(l.sol.begin(), l.sol.end(), 0.0f);
      return;
    }
    const double a1 = alpha1 / rho1;
    const auto [rt2, rhs2] =
        ordered_sums<2>(n, n > kParallelMin, [&](std::size_t k, std::array<double, 2>& acc) {
          l.rt[k] = static_cast<float>(l.rhs[k] - a1 * l.v1[k]);
          acc[0] += static_cast<double>(l.rt[k]) * l.rt[k];
          acc[1] += static_cast<double>(l.rhs[k]) * l.rhs[k];
        });
    if (rt2 <= kKcycleTolerance * kKcycleTolerance * rhs2) {
#pragma omp parallel for schedule(static) if (n > kParallelMin)
      for (std::size_t k = 0; k < n; ++k) l.sol[k] = static_cast<float>(a1 * l.c1[k]);
      return;
    }
    cycle(lv, l.rt, l.c2);
    const std::array<double, 3> d2 = mg::multiply_dot(l, l.c2, l.v2, l.v1, l.rt);
    const double beta = d2[0];
    const double gamma = d2[1];
    const double alpha2 = d2[2];
    const double rho2 = beta - gamma * gamma / rho1;
    if (!(rho2 > 0.0)) {
#pragma omp parallel for schedule(static) if (n > kParallelMin)
      for (std::size_t k = 0; k < n; ++k) l.sol[k] = static_cast<float>(a1 * l.c1[k]);
      return;
    }
    const double w1 = a1 - gamma * alpha2 / (rho1 * rho2);
    const double w2 = alpha2 / rho2;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t k = 0; k < n; ++k) l.sol[k] = static_cast<float>(w1 * l.c1[k] + w2 * l.c2[k]);
  }

  // Jacobi-preconditioned CG on a large coarsest level, to a relative residual of 1e-3.
  static void iterate_coarsest(mg::Level& l) {
    const std::size_t n = l.n;
    LargeVector<float>& r = l.r;
    LargeVector<float>& z = l.c1;
    LargeVector<float>& p = l.c2;
    LargeVector<float>& q = l.v1;
    std::copy(l.rhs.begin(), l.rhs.end(), r.begin());
    std::fill(l.sol.begin(), l.sol.end(), 0.0f);
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] = r[k] * l.inv_diag[k];
    double rz = dot(r, z);
    const double target = 1e-6 * dot(r, r);
    for (std::size_t it = 0; it < 10 * n && dot(r, r) > target; ++it) {
      mg::multiply(l, p, q);
      const double pq = dot(p, q);
      if (!(pq > 0.0)) break;
      const double alpha = rz / pq;
      for (std::size_t k = 0; k < n; ++k) {
        l.sol[k] += static_cast<float>(alpha * p[k]);
        r[k] -= static_cast<float>(alpha * q[k]);
        z[k] = r[k] * l.inv_diag[k];
      }
      const double rz_new = dot(r, z);
      const double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t k = 0; k < n; ++k) p[k] = static_cast<float>(z[k] + beta * p[k]);
    }
  }

  mg::FineLevel fine_;
  std::vector<mg::Level> levels_;  // levels_[0] is level 1
  mg::DenseCholesky coarsest_;
};

}  // namespace

SolveReport MultigridCgSolver::solve(const StencilSystem& a, std::span<const double> b,
                                     std::span<double> x, const SolverParams& params,
                                     const SolveControl& control) {
  // Grid-independent: 10-20 iterations on every map kind in docs/solver.md; 500 is a wide margin.
  return solve_preconditioned<AggregationMultigrid>(a, b, x, params, control, name(), 500);
}

}  // namespace ghpf::detail

namespace ghpf::detail {

std::unique_ptr<Preconditioner> make_multigrid_preconditioner(const StencilSystem& a) {
  return std::make_unique<AggregationMultigrid>(a);
}

}  // namespace ghpf::detail
