// SPDX-License-Identifier: Apache-2.0
#include "solver/mg/levels.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "ghpf/error.hpp"
#include "solver/mg/galerkin.hpp"
#include "solver/ordered_sum.hpp"
#include "solver/parallel_threshold.hpp"

namespace ghpf::detail::mg {

namespace {

// A CSR level seen through the graph interface of mg_galerkin.hpp.
struct CsrGraph {
  const Level& l;
  std::size_t size() const { return l.n; }
  bool active(std::size_t) const { return true; }
  double extra(std::size_t i) const { return l.extra[i]; }
  template <class F>
  void couplings(std::size_t i, F&& f) const {
    for (std::uint32_t k = l.row[i]; k < l.row[i + 1]; ++k) {
      if (l.val[k] < 0.0f) f(l.col[k], -static_cast<double>(l.val[k]));
    }
  }
  std::array<std::int32_t, 3> block(std::size_t i) const { return {l.bx[i], l.by[i], l.bz[i]}; }
};

}  // namespace

namespace {

// A coupling below this fraction of both its rows' diagonals is dropped from a coarse level
// (2^-24: below the float rounding of either diagonal, so neither row can tell it is there).
// Schur complements of eliminated nodes leave many such couplings on the coarse levels of
// P = 1e-6 obstacle volumes (rows of 100-400 entries down to 1e-25): without them the deep
// levels coarsen further (128^3: 1419 nodes left after 10 levels before, 403 after 9) and
// the solve took 3.2 s instead of 3.7 s (2 threads, 17 iterations both). A node never loses
// its largest coupling this way unless its row sum dominates its diagonal.
constexpr float kNegligible = 0x1p-24f;

// Removes the couplings of l negligible to both their rows (l.diag must hold the diagonals).
void drop_negligible(Level& l) {
  std::uint32_t out = 0;
  std::uint32_t begin = 0;
  for (std::size_t i = 0; i < l.n; ++i) {
    const std::uint32_t end = l.row[i + 1];
    for (std::uint32_t k = begin; k < end; ++k) {
      if (-l.val[k] >= kNegligible * std::min(l.diag[i], l.diag[l.col[k]])) {
        l.col[out] = l.col[k];
        l.val[out] = l.val[k];
        ++out;
      }
    }
    begin = end;
    l.row[i + 1] = out;
  }
  l.col.resize(out);
  l.val.resize(out);
}

// The blocks of rows of the hybrid Gauss-Seidel on a level above kParallelMin rows: a constant,
// not the thread count, so that the smoother (and with it V) is the same for every thread
// count and for a build without OpenMP; each thread sweeps whole blocks. Eight keep the Jacobi
// couplings between blocks a small share of a level's rows and feed up to eight cores.
constexpr std::size_t kRowBlocks = 8;

bool blocked(const Level& l) {
  return l.n > kParallelMin;
}

double row_diagonal(const Level& l, std::size_t i) {
  double d = l.extra[i];
  for (std::uint32_t k = l.row[i]; k < l.row[i + 1]; ++k) d -= l.val[k];
  return d;
}

}  // namespace

void Level::prepare() {
  inv_diag.resize(n);
  diag.resize(n);
  lower_end.resize(n);
  for (std::size_t i = 0; i < n; ++i) diag[i] = static_cast<float>(row_diagonal(*this, i));
  drop_negligible(*this);
  for (std::size_t i = 0; i < n; ++i) {
    // Columns below the row first (the order inside a row is free): the sweep from zero reads
    // and scatters only those.
    std::uint32_t mid = row[i];
    for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
      if (col[k] < i) {
        std::swap(col[k], col[mid]);
        std::swap(val[k], val[mid]);
        ++mid;
      }
    }
    lower_end[i] = mid;
    const double d = row_diagonal(*this, i);
    if (!(d > 0.0)) throw Error(ErrorCode::kInternal, "mg: a coarse level has a zero diagonal");
    diag[i] = static_cast<float>(d);
    inv_diag[i] = static_cast<float>(1.0 / d);
  }
  for (auto* v : {&rhs, &sol, &r, &c1, &v1, &c2, &v2, &rt}) v->assign(n, 0.0f);
  // The rows of a blocked level coupled to another row block take the Jacobi path of the
  // sweeps; the others run without a test per coupling. `frozen` lists the rows whose x
  // another block reads (the columns of those couplings), the only ones the sweep copies.
  crosses.clear();
  frozen_rows.clear();
  if (blocked(*this)) {
    crosses.assign(n, 0);
    std::vector<std::uint8_t> read(n, 0);
    for (std::size_t t = 0; t < kRowBlocks; ++t) {
      const std::size_t begin = n * t / kRowBlocks, end = n * (t + 1) / kRowBlocks;
      for (std::size_t i = begin; i < end; ++i) {
        for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
          if (col[k] < begin || col[k] >= end) {
            crosses[i] = 1;
            read[col[k]] = 1;
          }
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (read[i]) frozen_rows.push_back(static_cast<Index>(i));
    }
  }
}

std::size_t aggregate(Level& l, bool similar_scale) {
  return aggregate_nodes(CsrGraph{l}, similar_scale, l.aggregate);
}

std::size_t pair(Level& l) {
  return pair_nodes(CsrGraph{l}, l.aggregate);
}

Level coarsen(Level& f, std::size_t nc) {
  index_members(f, nc);
  return galerkin(CsrGraph{f}, f.aggregate, f.members, nc);
}

void index_members(Level& l, std::size_t nc) {
  l.members = group_members(l.aggregate, nc);
  l.eliminated.clear();
  for (std::size_t i = 0; i < l.n; ++i) {
    if (l.aggregate[i] == kNoAggregate) l.eliminated.push_back(static_cast<Index>(i));
  }
}

void multiply(const Level& l, std::span<const float> x, std::span<float> y) {
  const std::size_t n = l.n;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    // Flux form: sum g (x_i - x_j) is exact for a constant x, where d x_i - sum g x_j in single
    // precision would leave the rounding of d (a pocket sealed by P = 1e-6 walls has
    // d = 4 + 4e-6: the leak is below float resolution of d).
    const float xi = x[i];
    float s = l.extra[i] * xi;
    for (std::uint32_t k = l.row[i]; k < l.row[i + 1]; ++k) s -= l.val[k] * (xi - x[l.col[k]]);
    y[i] = s;
  }
}

std::array<double, 3> multiply_dot(const Level& l, std::span<const float> x, std::span<float> y,
                                   std::span<const float> u, std::span<const float> w) {
  const std::size_t n = l.n;
  const bool with_w = !w.empty();
  return ordered_sums<3>(n, n > kParallelMin, [&](std::size_t i, std::array<double, 3>& acc) {
    const float xi = x[i];
    // Two partial sums, as in the Gauss-Seidel sweep: the row's products do not wait on one
    // another.
    float s = l.extra[i] * xi, t = 0.0f;
    std::uint32_t k = l.row[i];
    const std::uint32_t hi = l.row[i + 1];
    for (; k + 1 < hi; k += 2) {
      s -= l.val[k] * (xi - x[l.col[k]]);
      t -= l.val[k + 1] * (xi - x[l.col[k + 1]]);
    }
    if (k < hi) s -= l.val[k] * (xi - x[l.col[k]]);
    s += t;
    y[i] = s;
    acc[0] += static_cast<double>(xi) * s;
    acc[1] += static_cast<double>(xi) * u[i];
    if (with_w) acc[2] += static_cast<double>(xi) * w[i];
  });
}

namespace {

// Gauss-Seidel over rows [begin, end) in the given direction. kBlocked: columns outside the
// range are read from `outside` (the values before the sweep), so two threads never touch one
// entry; otherwise the range is the whole level and `outside` is not read.
template <bool kBlocked>
void gauss_seidel_rows(const Level& l, std::span<const float> b, std::span<float> x,
                       std::span<const float> outside, std::size_t begin, std::size_t end,
                       bool forward) {
  for (std::size_t step = begin; step < end; ++step) {
    const std::size_t i = forward ? step : begin + end - 1 - step;
    float s = b[i];
    if (kBlocked && l.crosses[i]) {
      for (std::uint32_t k = l.row[i]; k < l.row[i + 1]; ++k) {
        const Index j = l.col[k];
        s -= l.val[k] * (j >= begin && j < end ? x[j] : outside[j]);
      }
    } else {
      // Two partial sums: the row's products do not wait on one another.
      float t = 0.0f;
      std::uint32_t k = l.row[i];
      const std::uint32_t hi = l.row[i + 1];
      for (; k + 1 < hi; k += 2) {
        s -= l.val[k] * x[l.col[k]];
        t -= l.val[k + 1] * x[l.col[k + 1]];
      }
      if (k < hi) s -= l.val[k] * x[l.col[k]];
      s += t;
    }
    x[i] = s * l.inv_diag[i];
  }
}

// Forward Gauss-Seidel from x = 0 over rows [begin, end), with r = b - A x of the result for
// the couplings inside the range: after the sweep row i's own equation holds for the x_j,
// j < i, so r_i = -sum_{j > i} a_ij x_j, which each later row j scatters into r_i as soon as
// x_j is known (A is symmetric). Columns outside the range count as x = 0 in the sweep (the
// hybrid Gauss-Seidel from zero); rows that have such columns are listed in `border` for the
// caller to add those couplings once every thread is done.
template <bool kBlocked>
void forward_from_zero_rows(const Level& l, std::span<const float> b, std::span<float> x,
                            std::span<float> r, std::size_t begin, std::size_t end,
                            std::vector<Index>& border) {
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t lo = l.row[i], mid = l.lower_end[i];
    float s = b[i];
    const bool crosses = kBlocked && l.crosses[i];
    if (crosses) {
      for (std::uint32_t k = lo; k < mid; ++k) {
        if (l.col[k] >= begin) s -= l.val[k] * x[l.col[k]];
      }
    } else {
      for (std::uint32_t k = lo; k < mid; ++k) s -= l.val[k] * x[l.col[k]];
    }
    const float xi = s * l.inv_diag[i];
    x[i] = xi;
    r[i] = 0.0f;
    if (crosses) {
      for (std::uint32_t k = lo; k < mid; ++k) {
        if (l.col[k] >= begin) r[l.col[k]] -= l.val[k] * xi;
      }
      border.push_back(static_cast<Index>(i));
    } else {
      for (std::uint32_t k = lo; k < mid; ++k) r[l.col[k]] -= l.val[k] * xi;
    }
  }
}

}  // namespace

void gauss_seidel(Level& l, std::span<const float> b, std::span<float> x, bool forward) {
  const std::size_t n = l.n;
  if (!blocked(l)) {
    gauss_seidel_rows<false>(l, b, x, x, 0, n, forward);
    return;
  }
  // Hybrid Gauss-Seidel (as hypre's default relaxation): Gauss-Seidel inside each block of
  // rows, Jacobi across the block borders. The forward and the backward sweep stay each other's
  // adjoint, so the K-cycle remains a symmetric preconditioner.
  // Only rows coupled across a block border are read from another block.
  l.frozen.resize(n);
  for (const Index i : l.frozen_rows) l.frozen[i] = x[i];
#pragma omp parallel for schedule(static)
  for (std::size_t t = 0; t < kRowBlocks; ++t) {
    gauss_seidel_rows<true>(l, b, x, l.frozen, n * t / kRowBlocks, n * (t + 1) / kRowBlocks,
                            forward);
  }
}

void smooth_from_zero(Level& l, std::span<const float> b, std::span<float> x, std::span<float> r) {
  const std::size_t n = l.n;
  if (!blocked(l)) {
    l.border.resize(1);
    forward_from_zero_rows<false>(l, b, x, r, 0, n, l.border[0]);
    return;
  }
  l.border.resize(kRowBlocks);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::size_t t = 0; t < kRowBlocks; ++t) {
      std::vector<Index>& border = l.border[t];
      border.clear();
      forward_from_zero_rows<true>(l, b, x, r, n * t / kRowBlocks, n * (t + 1) / kRowBlocks,
                                   border);
    }
    // The implicit barrier of the loop above: every block's x is final before the borders
    // take their couplings to the other blocks.
#pragma omp for schedule(static)
    for (std::size_t t = 0; t < kRowBlocks; ++t) {
      const std::size_t begin = n * t / kRowBlocks, end = n * (t + 1) / kRowBlocks;
      for (const Index i : l.border[t]) {
        float s = r[i];
        for (std::uint32_t k = l.row[i]; k < l.row[i + 1]; ++k) {
          const Index j = l.col[k];
          if (j < begin || j >= end) s -= l.val[k] * x[j];
        }
        r[i] = s;
      }
    }
  }
}

void restrict_to(const Level& f, std::span<const float> r, std::span<float> rc) {
  // Each aggregate gathers the residual of its members (threads own whole aggregates), then
  // each eliminated node passes r_i g_ij / d_i to its neighbours' aggregates (P^T).
  const std::size_t nc = rc.size();
  const Members& m = f.members;
#pragma omp parallel for schedule(static) if (f.n > kParallelMin)
  for (std::size_t a = 0; a < nc; ++a) {
    float s = 0.0f;
    for (Index k = m.start[a]; k < m.start[a + 1]; ++k) s += r[m.list[k]];
    rc[a] = s;
  }
  for (const Index i : f.eliminated) {
    const float w = r[i] * f.inv_diag[i];
    for (std::uint32_t k = f.row[i]; k < f.row[i + 1]; ++k) {
      const Index aj = f.aggregate[f.col[k]];
      if (aj != kNoAggregate) rc[aj] -= f.val[k] * w;
    }
  }
}

void prolong_add(const Level& f, std::span<const float> e, std::span<float> x) {
  const std::size_t n = f.n;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    const Index a = f.aggregate[i];
    if (a != kNoAggregate) {
      x[i] += e[a];
      continue;
    }
    float s = 0.0f;
    for (std::uint32_t k = f.row[i]; k < f.row[i + 1]; ++k) {
      const Index aj = f.aggregate[f.col[k]];
      if (aj != kNoAggregate) s -= f.val[k] * e[aj];
    }
    x[i] += s * f.inv_diag[i];
  }
}

void DenseCholesky::factor(const Level& a) {
  m_ = a.n;
  std::vector<double> full(m_ * m_, 0.0);
  for (std::size_t i = 0; i < m_; ++i) {
    full[i * m_ + i] = a.diag[i];
    for (std::uint32_t k = a.row[i]; k < a.row[i + 1]; ++k) full[i * m_ + a.col[k]] += a.val[k];
  }
  for (std::size_t k = 0; k < m_; ++k) {
    double d = full[k * m_ + k];
    for (std::size_t p = 0; p < k; ++p) d -= full[k * m_ + p] * full[k * m_ + p];
    if (!(d > 0.0)) {
      throw Error(ErrorCode::kInternal, "mg: coarsest operator is not positive definite");
    }
    d = std::sqrt(d);
    full[k * m_ + k] = d;
    for (std::size_t r = k + 1; r < m_; ++r) {
      double s = full[r * m_ + k];
      for (std::size_t p = 0; p < k; ++p) s -= full[r * m_ + p] * full[k * m_ + p];
      full[r * m_ + k] = s / d;
    }
  }
  packed_.resize(m_ * (m_ + 1) / 2);
  for (std::size_t k = 0; k < m_; ++k) {
    std::copy(&full[k * m_], &full[k * m_] + k + 1, &packed_[k * (k + 1) / 2]);
  }
  y_.assign(m_, 0.0);
}

void DenseCholesky::solve(std::span<const float> b, std::span<float> x) const {
  // Both substitutions walk the rows of the packed factor in memory order: forward L y = b by
  // dot products with row k (in four partial sums: one chain of dependent additions was
  // latency-bound), backward L^T x = y by subtracting row k times x_k (the K-cycle
  // solves this level up to 2^l times per outer iteration; the column walk of L^T missed the
  // cache on every entry).
  std::vector<double>& y = y_;
  for (std::size_t k = 0; k < m_; ++k) {
    const double* row = &packed_[k * (k + 1) / 2];
    std::array<double, 4> s{static_cast<double>(b[k]), 0.0, 0.0, 0.0};
    std::size_t p = 0;
    for (; p + 4 <= k; p += 4) {
      for (std::size_t q = 0; q < 4; ++q) s[q] -= row[p + q] * y[p + q];
    }
    for (; p < k; ++p) s[0] -= row[p] * y[p];
    y[k] = ((s[0] + s[1]) + (s[2] + s[3])) / row[k];
  }
  for (std::size_t k = m_; k-- > 0;) {
    const double* row = &packed_[k * (k + 1) / 2];
    const double yk = y[k] / row[k];
    y[k] = yk;
    for (std::size_t p = 0; p < k; ++p) y[p] -= row[p] * yk;
  }
  for (std::size_t k = 0; k < m_; ++k) x[k] = static_cast<float>(y[k]);
}

}  // namespace ghpf::detail::mg
