// SPDX-License-Identifier: Apache-2.0
// The first aggregation multigrid ("mg-csr"): CSR on every level, double precision, sequential
// Gauss-Seidel. Kept as the baseline the fast solver (mg_solver.cpp) is measured against.
//
// Aggregates are grown inside a geometric 2 x 2 (2 x 2 x 2 in 3D) block of the level below (so they
// stay compact and the hierarchy is about log4 N deep), but a cell joins an aggregate only across a
// coupling that both sides find strong (at least kStrength of their largest coupling). So an
// aggregate never spans a wall, a one-cell corridor is never merged with the corridor beside it,
// and a P = 1e-6 cell is never averaged with its P = 1 neighbours: what defeats geometric multigrid
// on obstacle maps (issue notes in docs/solver.md). Coarse operators are Galerkin with
// piecewise-constant prolongation (the summed couplings between aggregates), so they stay
// M-matrices. Unsmoothed aggregation needs Krylov acceleration on the coarse levels to be
// grid-independent: each coarse problem is solved by up to two steps of flexible CG preconditioned
// by the next level (Notay's K-cycle). Smoother: symmetric Gauss-Seidel (forward before, backward
// after), so the cycle is symmetric.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "cg_solver.hpp"
#include "ghpf/error.hpp"
#include "ordered_sum.hpp"
#include "pcg.hpp"

namespace ghpf::detail {

namespace {

constexpr std::size_t kCoarsestSize = 300;  // solved directly (dense Cholesky)
constexpr double kStrength = 0.25;          // both-sided strength of connection
constexpr double kKcycleTolerance = 0.25;   // skip the second Krylov step below this ratio
constexpr double kStalled = 0.97;           // coarse/fine size ratio that counts as no progress
constexpr int kMaxLevels = 60;
// Below this many nodes a loop runs on one thread: the K-cycle visits the small coarse levels
// thousands of times per iteration, and each parallel region costs a fork and a barrier.
constexpr std::size_t kParallelMin = 32768;

using Index = std::uint32_t;
constexpr Index kNone = static_cast<Index>(-1);

// Off-diagonal couplings in CSR (values are the negative conductances) and the diagonal apart.
struct Matrix {
  std::size_t n = 0;
  std::vector<std::size_t> row{0};
  std::vector<Index> col;
  std::vector<double> val;
  std::vector<double> diag;
};

struct Level {
  Matrix a;
  std::vector<double> inv_diag;
  std::vector<std::int32_t> bx, by, bz;  // geometric block of each node, for the next grouping
  std::vector<Index> aggregate;          // node -> node of the next level
  // rhs/sol hold this level's coarse problem; the rest is scratch.
  std::vector<double> rhs, sol, r, c1, v1, c2, v2, rt;
};

void multiply(const Matrix& a, std::span<const double> x, std::span<double> y) {
  const std::size_t n = a.n;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    double s = a.diag[i] * x[i];
    for (std::size_t k = a.row[i]; k < a.row[i + 1]; ++k) s += a.val[k] * x[a.col[k]];
    y[i] = s;
  }
}

// Union-find with path halving, for growing aggregates.
struct DisjointSets {
  std::vector<Index> parent;
  explicit DisjointSets(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), Index{0});
  }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Assigns every node of `l` to an aggregate; returns the aggregate count.
std::size_t aggregate(Level& l, double strength, bool attach_loners) {
  const Matrix& a = l.a;
  std::vector<double> strongest(a.n, 0.0);
  for (std::size_t i = 0; i < a.n; ++i) {
    for (std::size_t k = a.row[i]; k < a.row[i + 1]; ++k)
      strongest[i] = std::max(strongest[i], -a.val[k]);
  }
  DisjointSets sets(a.n);
  auto same_group = [&](std::size_t i, Index j) {
    return l.bx[i] / 2 == l.bx[j] / 2 && l.by[i] / 2 == l.by[j] / 2 && l.bz[i] / 2 == l.bz[j] / 2;
  };
  std::vector<std::uint8_t> joined(a.n, 0);
  for (std::size_t i = 0; i < a.n; ++i) {
    for (std::size_t k = a.row[i]; k < a.row[i + 1]; ++k) {
      const Index j = a.col[k];
      const double g = -a.val[k];
      if (j > i && same_group(i, j) && g > 0.0 && g >= strength * strongest[i] &&
          g >= strength * strongest[j]) {
        sets.unite(static_cast<Index>(i), j);
        joined[i] = joined[j] = 1;
      }
    }
  }
  // In the fallback, a node left alone joins the neighbour in its block that it couples to most.
  std::vector<std::pair<Index, Index>> choices;
  for (std::size_t i = 0; i < a.n && attach_loners; ++i) {
    if (joined[i]) continue;
    double best = 0.0;
    Index pick = kNone;
    for (std::size_t k = a.row[i]; k < a.row[i + 1]; ++k) {
      if (-a.val[k] > best && same_group(i, a.col[k])) {
        best = -a.val[k];
        pick = a.col[k];
      }
    }
    if (pick != kNone) choices.emplace_back(static_cast<Index>(i), pick);
  }
  for (const auto& [i, j] : choices) sets.unite(i, j);
  l.aggregate.assign(a.n, 0);
  std::vector<Index> id(a.n, kNone);
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.n; ++i) {
    const Index root = sets.find(static_cast<Index>(i));
    if (id[root] == static_cast<Index>(-1)) id[root] = static_cast<Index>(count++);
    l.aggregate[i] = id[root];
  }
  return count;
}

// Galerkin coarse operator P^T A P for piecewise-constant P, and the coarse nodes' blocks.
Level coarsen(const Level& f, std::size_t nc) {
  Level c;
  Matrix& ac = c.a;
  ac.n = nc;
  ac.diag.assign(nc, 0.0);
  c.bx.assign(nc, 0);
  c.by.assign(nc, 0);
  c.bz.assign(nc, 0);
  // Members of each aggregate, by counting sort.
  std::vector<std::size_t> start(nc + 1, 0);
  for (const Index g : f.aggregate) ++start[g + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Index> members(f.a.n);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < f.a.n; ++i) members[fill[f.aggregate[i]]++] = static_cast<Index>(i);

  std::vector<std::int64_t> slot(nc, -1);  // position of coarse column J in the row being built
  ac.row.assign(1, 0);
  for (std::size_t g = 0; g < nc; ++g) {
    const std::size_t row_begin = ac.col.size();
    double diag = 0.0;
    for (std::size_t m = start[g]; m < start[g + 1]; ++m) {
      const Index i = members[m];
      diag += f.a.diag[i];
      for (std::size_t k = f.a.row[i]; k < f.a.row[i + 1]; ++k) {
        const Index gj = f.aggregate[f.a.col[k]];
        if (gj == g) {
          diag += f.a.val[k];  // a coupling inside the aggregate cancels against the diagonal
          continue;
        }
        if (slot[gj] < 0) {
          slot[gj] = static_cast<std::int64_t>(ac.col.size());
          ac.col.push_back(gj);
          ac.val.push_back(0.0);
        }
        ac.val[static_cast<std::size_t>(slot[gj])] += f.a.val[k];
      }
    }
    for (std::size_t k = row_begin; k < ac.col.size(); ++k) slot[ac.col[k]] = -1;
    ac.diag[g] = diag;
    ac.row.push_back(ac.col.size());
    const Index first = members[start[g]];
    c.bx[g] = f.bx[first] / 2;
    c.by[g] = f.by[first] / 2;
    c.bz[g] = f.bz[first] / 2;
  }
  return c;
}

void prepare(Level& l, bool coarse) {
  const std::size_t n = l.a.n;
  l.inv_diag.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(l.a.diag[i] > 0.0)) throw Error(ErrorCode::kInternal, "mg: a level has a zero diagonal");
    l.inv_diag[i] = 1.0 / l.a.diag[i];
  }
  l.r.assign(n, 0.0);
  l.rhs.assign(n, 0.0);
  l.sol.assign(n, 0.0);
  if (coarse) {
    for (auto* v : {&l.c1, &l.v1, &l.c2, &l.v2, &l.rt}) v->assign(n, 0.0);
  }
}

// Dense Cholesky factor of the coarsest operator.
class DenseCholesky {
 public:
  void factor(const Matrix& a) {
    m_ = a.n;
    l_.assign(m_ * m_, 0.0);
    for (std::size_t i = 0; i < m_; ++i) {
      l_[i * m_ + i] = a.diag[i];
      for (std::size_t k = a.row[i]; k < a.row[i + 1]; ++k) l_[i * m_ + a.col[k]] = a.val[k];
    }
    for (std::size_t k = 0; k < m_; ++k) {
      double d = l_[k * m_ + k];
      for (std::size_t p = 0; p < k; ++p) d -= l_[k * m_ + p] * l_[k * m_ + p];
      if (!(d > 0.0))
        throw Error(ErrorCode::kInternal, "mg: coarsest operator is not positive definite");
      d = std::sqrt(d);
      l_[k * m_ + k] = d;
      for (std::size_t r = k + 1; r < m_; ++r) {
        double s = l_[r * m_ + k];
        for (std::size_t p = 0; p < k; ++p) s -= l_[r * m_ + p] * l_[k * m_ + p];
        l_[r * m_ + k] = s / d;
      }
    }
  }
  void solve(std::span<const double> b, std::span<double> x) const {
    for (std::size_t k = 0; k < m_; ++k) {
      double s = b[k];
      for (std::size_t p = 0; p < k; ++p) s -= l_[k * m_ + p] * x[p];
      x[k] = s / l_[k * m_ + k];
    }
    for (std::size_t k = m_; k-- > 0;) {
      double s = x[k];
      for (std::size_t r = k + 1; r < m_; ++r) s -= l_[r * m_ + k] * x[r];
      x[k] = s / l_[k * m_ + k];
    }
  }

 private:
  std::size_t m_ = 0;
  std::vector<double> l_;
};

class AggregationMultigrid final : public Preconditioner {
 public:
  explicit AggregationMultigrid(const StencilSystem& s) {
    levels_.push_back(finest_level(s));
    prepare(levels_.back(), false);
    while (levels_.back().a.n > kCoarsestSize && static_cast<int>(levels_.size()) < kMaxLevels) {
      Level& f = levels_.back();
      // Strong couplings only. Loners (cells no neighbour finds strong, such as isolated
      // P = 1e-6 cells) stay singletons level after level; joining them to a free neighbour
      // would spoil the coarse representation of pockets sealed off by weak walls (measured:
      // 19 -> 164+ iterations), so only when a level barely shrinks does every coupled pair in
      // a block join.
      const double stalled = kStalled * static_cast<double>(f.a.n);
      std::size_t nc = aggregate(f, kStrength, false);
      if (nc > stalled) nc = aggregate(f, 0.0, true);
      Level c = coarsen(f, nc);
      prepare(c, true);
      levels_.push_back(std::move(c));
    }
    coarsest_.factor(levels_.back().a);
  }

  void apply(std::span<const double> r, std::span<double> z) override {
    Level& top = levels_.front();
    const std::size_t n = compact_to_cell_.size();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t k = 0; k < n; ++k) top.rhs[k] = r[compact_to_cell_[k]];
    if (levels_.size() == 1) {
      coarsest_.solve(top.rhs, top.sol);
    } else {
      cycle(0, top.rhs, top.sol);
    }
    std::fill(z.begin(), z.end(), 0.0);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t k = 0; k < n; ++k) z[compact_to_cell_[k]] = top.sol[k];
  }

 private:
  // The unknowns of the 5/7-point system as a matrix; node coordinates are the cell (i, j, k).
  Level finest_level(const StencilSystem& s) {
    std::vector<Index> compact(s.size(), static_cast<Index>(-1));
    for (std::size_t c = 0; c < s.size(); ++c) {
      if (s.unknown[c]) {
        compact[c] = static_cast<Index>(compact_to_cell_.size());
        compact_to_cell_.push_back(c);
      }
    }
    Level l;
    Matrix& a = l.a;
    a.n = compact_to_cell_.size();
    a.diag.resize(a.n);
    l.bx.resize(a.n);
    l.by.resize(a.n);
    l.bz.resize(a.n);
    const bool up = s.has_up();
    a.col.reserve((up ? 6 : 4) * a.n);
    a.val.reserve((up ? 6 : 4) * a.n);
    const std::size_t nx = static_cast<std::size_t>(s.nx);
    const std::size_t ny = static_cast<std::size_t>(s.ny);
    const std::size_t nz = static_cast<std::size_t>(s.nz);
    const std::size_t layer = s.layer();
    for (std::size_t k = 0; k < a.n; ++k) {
      const std::size_t c = compact_to_cell_[k];
      const std::size_t i = c % nx;
      const std::size_t j = (c / nx) % ny;
      const std::size_t z = c / layer;
      auto add = [&](std::size_t other, double g) {
        if (g > 0.0 && compact[other] != static_cast<Index>(-1)) {
          a.col.push_back(compact[other]);
          a.val.push_back(-g);
        }
      };
      if (up && z > 0) add(c - layer, s.up[c - layer]);
      if (j > 0) add(c - nx, s.north[c - nx]);
      if (i > 0) add(c - 1, s.east[c - 1]);
      if (i + 1 < nx) add(c + 1, s.east[c]);
      if (j + 1 < ny) add(c + nx, s.north[c]);
      if (up && z + 1 < nz) add(c + layer, s.up[c]);
      a.row.push_back(a.col.size());
      a.diag[k] = s.diagonal(c);
      l.bx[k] = static_cast<std::int32_t>(i);
      l.by[k] = static_cast<std::int32_t>(j);
      l.bz[k] = static_cast<std::int32_t>(z);
    }
    return l;
  }

  static void gauss_seidel(const Level& l, std::span<const double> b, std::span<double> x,
                           bool forward) {
    const Matrix& a = l.a;
    const std::size_t n = a.n;
    for (std::size_t step = 0; step < n; ++step) {
      const std::size_t i = forward ? step : n - 1 - step;
      double s = b[i];
      for (std::size_t k = a.row[i]; k < a.row[i + 1]; ++k) s -= a.val[k] * x[a.col[k]];
      x[i] = s * l.inv_diag[i];
    }
  }

  // x = B_l b: forward Gauss-Seidel, coarse correction, backward Gauss-Seidel.
  void cycle(std::size_t lv, std::span<const double> b, std::span<double> x) {
    Level& l = levels_[lv];
    Level& c = levels_[lv + 1];
    std::fill(x.begin(), x.end(), 0.0);
    gauss_seidel(l, b, x, true);
    multiply(l.a, x, l.r);
    const std::size_t n = l.a.n;
    std::fill(c.rhs.begin(), c.rhs.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) c.rhs[l.aggregate[i]] += b[i] - l.r[i];
    coarse_solve(lv + 1);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) x[i] += c.sol[l.aggregate[i]];
    gauss_seidel(l, b, x, false);
  }

  // Approximately solves level lv's problem rhs -> sol (K-cycle: two flexible CG steps).
  void coarse_solve(std::size_t lv) {
    Level& l = levels_[lv];
    if (lv + 1 == levels_.size()) {
      coarsest_.solve(l.rhs, l.sol);
      return;
    }
    const std::size_t n = l.a.n;
    cycle(lv, l.rhs, l.c1);
    multiply(l.a, l.c1, l.v1);
    const double rho1 = dot(l.c1, l.v1);
    const double alpha1 = dot(l.c1, l.rhs);
    if (!(rho1 > 0.0)) {
      std::fill(l.sol.begin(), l.sol.end(), 0.0);
      return;
    }
    const double a1 = alpha1 / rho1;
    const auto [rt2, rhs2] =
        ordered_sums<2>(n, n > kParallelMin, [&](std::size_t k, std::array<double, 2>& acc) {
          l.rt[k] = l.rhs[k] - a1 * l.v1[k];
          acc[0] += l.rt[k] * l.rt[k];
          acc[1] += l.rhs[k] * l.rhs[k];
        });
    if (rt2 <= kKcycleTolerance * kKcycleTolerance * rhs2) {
      for (std::size_t k = 0; k < n; ++k) l.sol[k] = a1 * l.c1[k];
      return;
    }
    cycle(lv, l.rt, l.c2);
    multiply(l.a, l.c2, l.v2);
    const double gamma = dot(l.c2, l.v1);
    const double beta = dot(l.c2, l.v2);
    const double alpha2 = dot(l.c2, l.rt);
    const double rho2 = beta - gamma * gamma / rho1;
    if (!(rho2 > 0.0)) {
      for (std::size_t k = 0; k < n; ++k) l.sol[k] = a1 * l.c1[k];
      return;
    }
    const double w1 = a1 - gamma * alpha2 / (rho1 * rho2);
    const double w2 = alpha2 / rho2;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t k = 0; k < n; ++k) l.sol[k] = w1 * l.c1[k] + w2 * l.c2[k];
  }

  std::vector<std::size_t> compact_to_cell_;
  std::vector<Level> levels_;
  DenseCholesky coarsest_;
};

}  // namespace

SolveReport CsrMultigridCgSolver::solve(const StencilSystem& a, std::span<const double> b,
                                        std::span<double> x, const SolverParams& params,
                                        const SolveControl& control) {
  // Grid-independent: 15-20 iterations on every map kind in docs/solver.md; 500 is a wide margin.
  return solve_preconditioned<AggregationMultigrid>(a, b, x, params, control, name(), 500);
}

}  // namespace ghpf::detail
