// SPDX-License-Identifier: Apache-2.0
// Aggregation multigrid preconditioned flexible CG for the GHPF operator.
//
// Coarse levels aggregate 2 x 2 blocks of cells. With piecewise-constant prolongation the
// Galerkin operator P^T A P of a 5-point finite-volume operator is again 5-point: the coarse
// face conductance is the sum of the fine conductances crossing the block boundary, and the
// coarse Dirichlet coupling is the sum of the fine ones. So every level is the same structure,
// no index arrays, and a P = 0 wall stays a zero coupling on every level (aggregates never
// conduct through a wall, only within a block). Unsmoothed aggregation needs Krylov
// acceleration on the coarse levels to be grid-independent: each coarse problem is solved by
// two steps of flexible CG preconditioned by the next level (Notay's K-cycle).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "cg_solver.hpp"
#include "ghpf/error.hpp"
#include "pcg.hpp"

namespace ghpf::detail {

namespace {

constexpr std::size_t kCoarsestCells = 256;  // solved directly (dense Cholesky)
constexpr double kKcycleTolerance = 0.25;    // skip the second Krylov step below this ratio

struct Level {
  StencilSystem op;
  std::vector<double> inv_diag;
  // Work vectors: rhs/sol are this level's coarse problem, the rest K-cycle scratch.
  std::vector<double> r, rhs, sol, c1, v1, c2, v2, rt;
  std::size_t size() const { return op.size(); }
  std::size_t idx(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(op.nx) +
           static_cast<std::size_t>(i);
  }
};

void finish_level(Level& l, bool coarse) {
  const std::size_t n = l.size();
  l.inv_diag.assign(n, 0.0);
  for (int j = 0; j < l.op.ny; ++j) {
    for (int i = 0; i < l.op.nx; ++i) {
      const std::size_t c = l.idx(i, j);
      if (!l.op.unknown[c]) continue;
      double d = l.op.diag_extra[c] + l.op.east[c] + l.op.north[c];
      if (i > 0) d += l.op.east[c - 1];
      if (j > 0) d += l.op.north[c - static_cast<std::size_t>(l.op.nx)];
      l.inv_diag[c] = d > 0.0 ? 1.0 / d : 0.0;
    }
  }
  l.r.assign(n, 0.0);
  // The finest level is only smoothed; the Krylov scratch lives on the coarse levels.
  if (coarse) {
    for (auto* v : {&l.rhs, &l.sol, &l.c1, &l.v1, &l.c2, &l.v2, &l.rt}) v->assign(n, 0.0);
  }
}

Level coarsen(const Level& f) {
  Level c;
  c.op.nx = (f.op.nx + 1) / 2;
  c.op.ny = (f.op.ny + 1) / 2;
  const std::size_t n = c.size();
  c.op.east.assign(n, 0.0);
  c.op.north.assign(n, 0.0);
  c.op.diag_extra.assign(n, 0.0);
  c.op.unknown.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (int jc = 0; jc < c.op.ny; ++jc) {
    for (int ic = 0; ic < c.op.nx; ++ic) {
      const std::size_t k = c.idx(ic, jc);
      for (int dj = 0; dj < 2; ++dj) {
        const int j = 2 * jc + dj;
        if (j >= f.op.ny) continue;
        for (int di = 0; di < 2; ++di) {
          const int i = 2 * ic + di;
          if (i >= f.op.nx) continue;
          const std::size_t fc = f.idx(i, j);
          c.op.unknown[k] |= f.op.unknown[fc];
          c.op.diag_extra[k] += f.op.diag_extra[fc];
          // Fine faces on the block's east/north side cross into the next block; faces inside
          // the block cancel in P^T A P. The last column/row holds 0 by contract.
          if (di == 1) c.op.east[k] += f.op.east[fc];
          if (dj == 1) c.op.north[k] += f.op.north[fc];
        }
      }
    }
  }
  finish_level(c, true);
  return c;
}

// Dense Cholesky factor of the coarsest operator, over its unknowns.
struct DenseSolver {
  std::vector<std::size_t> cells;
  std::vector<double> l;  // lower triangle, row-major m x m
  std::vector<double> work;

  void factor(const Level& lv) {
    cells.clear();
    for (std::size_t c = 0; c < lv.size(); ++c) {
      if (lv.op.unknown[c]) cells.push_back(c);
    }
    const std::size_t m = cells.size();
    std::vector<long> pos(lv.size(), -1);
    for (std::size_t k = 0; k < m; ++k) pos[cells[k]] = static_cast<long>(k);
    l.assign(m * m, 0.0);
    const std::size_t nx = static_cast<std::size_t>(lv.op.nx);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t c = cells[k];
      l[k * m + k] = 1.0 / lv.inv_diag[c];
      const std::size_t i = c % nx;
      const std::size_t j = c / nx;
      auto couple = [&](std::size_t other, double g) {
        if (g == 0.0 || pos[other] < 0) return;
        l[k * m + static_cast<std::size_t>(pos[other])] -= g;
      };
      if (i + 1 < nx) couple(c + 1, lv.op.east[c]);
      if (i > 0) couple(c - 1, lv.op.east[c - 1]);
      if (j + 1 < static_cast<std::size_t>(lv.op.ny)) couple(c + nx, lv.op.north[c]);
      if (j > 0) couple(c - nx, lv.op.north[c - nx]);
    }
    for (std::size_t k = 0; k < m; ++k) {
      double d = l[k * m + k];
      for (std::size_t p = 0; p < k; ++p) d -= l[k * m + p] * l[k * m + p];
      if (!(d > 0.0))
        throw Error(ErrorCode::kInternal, "mg: coarsest operator is not positive definite");
      d = std::sqrt(d);
      l[k * m + k] = d;
      for (std::size_t r = k + 1; r < m; ++r) {
        double s = l[r * m + k];
        for (std::size_t p = 0; p < k; ++p) s -= l[r * m + p] * l[k * m + p];
        l[r * m + k] = s / d;
      }
    }
    work.assign(m, 0.0);
  }

  void solve(std::span<const double> b, std::span<double> x) {
    const std::size_t m = cells.size();
    for (std::size_t k = 0; k < m; ++k) {
      double s = b[cells[k]];
      for (std::size_t p = 0; p < k; ++p) s -= l[k * m + p] * work[p];
      work[k] = s / l[k * m + k];
    }
    for (std::size_t kk = m; kk-- > 0;) {
      double s = work[kk];
      for (std::size_t r = kk + 1; r < m; ++r) s -= l[r * m + kk] * work[r];
      work[kk] = s / l[kk * m + kk];
    }
    std::fill(x.begin(), x.end(), 0.0);
    for (std::size_t k = 0; k < m; ++k) x[cells[k]] = work[k];
  }
};

class AggregationMultigrid final : public Preconditioner {
 public:
  explicit AggregationMultigrid(const StencilSystem& a) {
    Level fine;
    fine.op = a;  // one copy of the fine operator; the fast solver issue removes it
    finish_level(fine, false);
    levels_.push_back(std::move(fine));
    while (levels_.back().size() > kCoarsestCells &&
           (levels_.back().op.nx > 1 || levels_.back().op.ny > 1)) {
      levels_.push_back(coarsen(levels_.back()));
    }
    coarsest_.factor(levels_.back());
  }

  void apply(std::span<const double> r, std::span<double> z) override {
    if (levels_.size() == 1) {
      coarsest_.solve(r, z);
      return;
    }
    cycle(0, r, z);
  }

  std::size_t level_count() const { return levels_.size(); }

 private:
  // Red-black Gauss-Seidel; `forward` = red then black, else black then red, so that the
  // post-smoother is the adjoint of the pre-smoother and the cycle stays symmetric.
  static void smooth(Level& l, std::span<const double> b, std::span<double> x, bool forward) {
    const std::size_t nx = static_cast<std::size_t>(l.op.nx);
    for (int pass = 0; pass < 2; ++pass) {
      const int colour = forward ? pass : 1 - pass;
#pragma omp parallel for schedule(static)
      for (int j = 0; j < l.op.ny; ++j) {
        for (int i = (j + colour) & 1; i < l.op.nx; i += 2) {
          const std::size_t c = l.idx(i, j);
          if (!l.op.unknown[c]) continue;
          double s = b[c];
          if (i + 1 < l.op.nx) s += l.op.east[c] * x[c + 1];
          if (i > 0) s += l.op.east[c - 1] * x[c - 1];
          if (j + 1 < l.op.ny) s += l.op.north[c] * x[c + nx];
          if (j > 0) s += l.op.north[c - nx] * x[c - nx];
          x[c] = s * l.inv_diag[c];
        }
      }
    }
  }

  // x = B_l b: one symmetric smoothing step around a coarse correction.
  void cycle(std::size_t lv, std::span<const double> b, std::span<double> x) {
    Level& l = levels_[lv];
    Level& c = levels_[lv + 1];
    std::fill(x.begin(), x.end(), 0.0);
    smooth(l, b, x, true);
    residual(l.op, b, x, l.r);
    restrict_to(l, l.r, c);
    coarse_solve(lv + 1);
    prolong_add(l, c.sol, x);
    smooth(l, b, x, false);
  }

  // Approximately solves level lv's problem rhs -> sol (K-cycle: two flexible CG steps).
  void coarse_solve(std::size_t lv) {
    Level& l = levels_[lv];
    if (lv + 1 == levels_.size()) {
      coarsest_.solve(l.rhs, l.sol);
      return;
    }
    const StencilSystem& a = l.op;
    cycle(lv, l.rhs, l.c1);
    ghpf::apply(a, l.c1, l.v1);
    const double rho1 = dot(l.c1, l.v1);
    const double alpha1 = dot(l.c1, l.rhs);
    if (!(rho1 > 0.0)) {
      std::fill(l.sol.begin(), l.sol.end(), 0.0);
      return;
    }
    const double a1 = alpha1 / rho1;
    const std::size_t n = l.size();
    double rt2 = 0.0;
    double rhs2 = 0.0;
#pragma omp parallel for reduction(+ : rt2, rhs2) schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      l.rt[k] = l.rhs[k] - a1 * l.v1[k];
      rt2 += l.rt[k] * l.rt[k];
      rhs2 += l.rhs[k] * l.rhs[k];
    }
    if (rt2 <= kKcycleTolerance * kKcycleTolerance * rhs2) {
#pragma omp parallel for schedule(static)
      for (std::size_t k = 0; k < n; ++k) l.sol[k] = a1 * l.c1[k];
      return;
    }
    cycle(lv, l.rt, l.c2);
    ghpf::apply(a, l.c2, l.v2);
    const double gamma = dot(l.c2, l.v1);
    const double beta = dot(l.c2, l.v2);
    const double alpha2 = dot(l.c2, l.rt);
    const double rho2 = beta - gamma * gamma / rho1;
    if (!(rho2 > 0.0)) {
#pragma omp parallel for schedule(static)
      for (std::size_t k = 0; k < n; ++k) l.sol[k] = a1 * l.c1[k];
      return;
    }
    const double w1 = a1 - gamma * alpha2 / (rho1 * rho2);
    const double w2 = alpha2 / rho2;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) l.sol[k] = w1 * l.c1[k] + w2 * l.c2[k];
  }

  static void restrict_to(const Level& f, std::span<const double> r, Level& c) {
#pragma omp parallel for schedule(static)
    for (int jc = 0; jc < c.op.ny; ++jc) {
      for (int ic = 0; ic < c.op.nx; ++ic) {
        double s = 0.0;
        for (int j = 2 * jc; j < std::min(2 * jc + 2, f.op.ny); ++j) {
          for (int i = 2 * ic; i < std::min(2 * ic + 2, f.op.nx); ++i) s += r[f.idx(i, j)];
        }
        c.rhs[c.idx(ic, jc)] = c.op.unknown[c.idx(ic, jc)] ? s : 0.0;
      }
    }
  }

  static void prolong_add(const Level& f, std::span<const double> xc, std::span<double> x) {
    const std::size_t ncx = static_cast<std::size_t>((f.op.nx + 1) / 2);
#pragma omp parallel for schedule(static)
    for (int j = 0; j < f.op.ny; ++j) {
      for (int i = 0; i < f.op.nx; ++i) {
        const std::size_t c = f.idx(i, j);
        if (f.op.unknown[c]) {
          x[c] += xc[static_cast<std::size_t>(j / 2) * ncx + static_cast<std::size_t>(i / 2)];
        }
      }
    }
  }

  std::vector<Level> levels_;
  DenseSolver coarsest_;
};

}  // namespace

SolveReport MultigridCgSolver::solve(const StencilSystem& a, std::span<const double> b,
                                     std::span<double> x, const SolverParams& params,
                                     const SolveControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  AggregationMultigrid m(a);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SolveReport report = run_pcg(a, b, x, m, params, control, name(), 500);
  report.setup_seconds = setup;
  return report;
}

}  // namespace ghpf::detail
