// SPDX-License-Identifier: Apache-2.0
#include "solver/mg/fine_level.hpp"

#include <array>
#include <cstdint>
#include <string>

#include "ghpf/error.hpp"
#include "solver/mg/galerkin.hpp"
#include "solver/parallel_threshold.hpp"

// A half-sweep writes the cells of one colour and reads only the other's, so its strided loop
// has no dependence between iterations; the compiler cannot see that through x's pointer.
#if defined(__clang__)
#define GHPF_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define GHPF_IVDEP _Pragma("GCC ivdep")
#else
#define GHPF_IVDEP
#endif

namespace ghpf::detail::mg {

namespace {

// The 5/7-point system seen through the graph interface of mg_galerkin.hpp (double faces).
// Cell coordinates use 32-bit division (cells are mg::Index, below 2^32): the setup divides
// several times per cell, and 64-bit division costs several times as much.
struct GridGraph {
  const StencilSystem& s;
  std::uint32_t nx, ny, layer;
  bool up;
  explicit GridGraph(const StencilSystem& a)
      : s(a),
        nx(static_cast<std::uint32_t>(a.nx)),
        ny(static_cast<std::uint32_t>(a.ny)),
        layer(static_cast<std::uint32_t>(a.layer())),
        up(a.has_up()) {}
  std::size_t size() const { return s.size(); }
  bool active(std::size_t c) const { return s.unknown[c] != 0; }
  double extra(std::size_t c) const { return s.diag_extra[c]; }
  template <class F>
  void couplings(std::size_t c, F&& f) const {
    const auto c32 = static_cast<std::uint32_t>(c);
    const std::uint32_t row = c32 / nx, i = c32 - row * nx, j = row % ny;
    auto visit = [&](std::size_t d, double g) {
      if (g > 0.0 && s.unknown[d]) f(d, g);
    };
    if (i > 0) visit(c - 1, s.east[c - 1]);
    if (i + 1 < nx) visit(c + 1, s.east[c]);
    if (j > 0) visit(c - nx, s.north[c - nx]);
    if (j + 1 < ny) visit(c + nx, s.north[c]);
    if (up) {
      if (c >= layer) visit(c - layer, s.up[c - layer]);
      if (c + layer < s.size()) visit(c + layer, s.up[c]);
    }
  }
  std::array<std::int32_t, 3> block(std::size_t c) const {
    const auto c32 = static_cast<std::uint32_t>(c);
    const std::uint32_t row = c32 / nx;
    return {static_cast<std::int32_t>(c32 - row * nx), static_cast<std::int32_t>(row % ny),
            static_cast<std::int32_t>(c32 / layer)};
  }
};

// b + sum g_n (x_n - x_i) for the inner cells 1 .. last - 1 of a row, the terms in
// RowStencil::flux's order (so the same bits). Only `out` is written, and no input aliases it:
// restrict lets the loop vectorise, which it did not through the RowStencil's ten pointers.
void inner_residuals(const float* __restrict x, const float* __restrict e,
                     const float* __restrict xs, const float* __restrict gs,
                     const float* __restrict xn, const float* __restrict gn,
                     const float* __restrict xd, const float* __restrict gd,
                     const float* __restrict xu, const float* __restrict gu,
                     const double* __restrict b, float* __restrict out, int last) {
  for (int i = 1; i < last; ++i) {
    const float xi = x[i];
    float s = 0.0f;
    s += e[i - 1] * (x[i - 1] - xi);
    s += e[i] * (x[i + 1] - xi);
    out[i] = static_cast<float>(b[i]) + (s + gs[i] * (xs[i] - xi) + gn[i] * (xn[i] - xi) +
                                         gd[i] * (xd[i] - xi) + gu[i] * (xu[i] - xi));
  }
}

}  // namespace

FineLevel::FineLevel(const StencilSystem& s) : nx_(s.nx), ny_(s.ny), nz_(s.nz), layer_(s.layer()) {
  if (s.size() >= kNoAggregate) {
    throw Error(ErrorCode::kTooLarge, "mg: " + std::to_string(s.size()) +
                                          " cells; the multigrid indexes cells in 32 bits");
  }
  const GridGraph g(s);
  aggregates_ = aggregate_nodes(g, false, aggregate_);
  const std::size_t n = s.size();
  {
    // The row of 2 x 2 blocks of each aggregate's first cell; restrict_residual's threads own
    // whole rows of blocks.
    const std::size_t sx = static_cast<std::size_t>(nx_);
    const std::size_t by = static_cast<std::size_t>((ny_ + 1) / 2);
    auto block_row = [&](std::size_t c) {
      return (c / layer_ / 2) * by + (c / sx % static_cast<std::size_t>(ny_)) / 2;
    };
    std::vector<std::size_t> home(aggregates_, SIZE_MAX);
    crosses_.assign(aggregates_, 0);
    for (std::size_t c = 0; c < n; ++c) {
      const Index a = aggregate_[c];
      if (a == kNoAggregate) continue;
      if (home[a] == SIZE_MAX) {
        home[a] = block_row(c);
      } else if (home[a] != block_row(c)) {
        crosses_[a] = 1;
      }
    }
    for (std::size_t c = 0; c < n; ++c) {
      const Index a = aggregate_[c];
      if (a != kNoAggregate && crosses_[a]) crossing_.push_back(static_cast<Index>(c));
    }
  }
  const bool up = s.has_up();
  east_.resize(n);
  north_.resize(n);
  if (up) up_.resize(n);
  inv_diag_.resize(n);
#pragma omp parallel for schedule(static) if (cells() > kParallelMin)
  for (std::size_t c = 0; c < n; ++c) {
    // Faces that touch a non-unknown are 0 by the StencilSystem contract.
    east_[c] = static_cast<float>(s.east[c]);
    north_[c] = static_cast<float>(s.north[c]);
    if (up) up_[c] = static_cast<float>(s.up[c]);
    inv_diag_[c] = s.unknown[c] ? static_cast<float>(1.0 / graph_diagonal(g, c)) : 0.0f;
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (s.unknown[c] && aggregate_[c] == kNoAggregate) eliminated_.push_back(static_cast<Index>(c));
    if (s.unknown[c] && s.diag_extra[c] != 0.0) {
      extra_.emplace_back(static_cast<Index>(c), static_cast<float>(s.diag_extra[c]));
    }
  }
  r_.assign(eliminated_.empty() ? 0 : n, 0.0f);
  x_.resize(n);
  zeros_.assign(static_cast<std::size_t>(nx_), 0.0f);
}

Level FineLevel::coarse_level(const StencilSystem& s) const {
  return galerkin(GridGraph(s), aggregate_, group_members(aggregate_, aggregates_), aggregates_);
}

template <class V>
float FineLevel::neighbour_sum(std::size_t c, int i, int j, int k, const V& x) const {
  const std::size_t sx = static_cast<std::size_t>(nx_);
  float s = 0.0f;
  if (i > 0) s += east_[c - 1] * x(c - 1);
  if (i + 1 < nx_) s += east_[c] * x(c + 1);
  if (j > 0) s += north_[c - sx] * x(c - sx);
  if (j + 1 < ny_) s += north_[c] * x(c + sx);
  if (!up_.empty()) {
    if (k > 0) s += up_[c - layer_] * x(c - layer_);
    if (k + 1 < nz_) s += up_[c] * x(c + layer_);
  }
  return s;
}

FineLevel::RowStencil FineLevel::row_stencil(std::span<const float> x, int j, int k) const {
  const std::size_t sx = static_cast<std::size_t>(nx_);
  const std::size_t base =
      (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j)) *
      sx;
  RowStencil r;
  r.x = x.data() + base;
  r.e = east_.data() + base;
  // A missing neighbour row is read through zero faces from this row's own x: the same sum as
  // the guarded one (adding 0 g x changes no bits of a finite sum), without the branches.
  const float* zero = zeros_.data();
  r.xs = j > 0 ? r.x - sx : r.x;
  r.gs = j > 0 ? north_.data() + base - sx : zero;
  r.xn = j + 1 < ny_ ? r.x + sx : r.x;
  r.gn = j + 1 < ny_ ? north_.data() + base : zero;
  if (!up_.empty()) {
    r.xd = k > 0 ? r.x - layer_ : r.x;
    r.gd = k > 0 ? up_.data() + base - layer_ : zero;
    r.xu = k + 1 < nz_ ? r.x + layer_ : r.x;
    r.gu = k + 1 < nz_ ? up_.data() + base : zero;
  } else {
    r.xd = r.xu = r.x;
    r.gd = r.gu = zero;
  }
  return r;
}

void FineLevel::sweep(int colour) {
  const int rows = ny_ * nz_;
  const int last = nx_ - 1;
#pragma omp parallel for schedule(static) if (cells() > kParallelMin)
  for (int row = 0; row < rows; ++row) {
    const int j = row % ny_, k = row / ny_;
    const RowStencil r = row_stencil(x_, j, k);
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
    float* x = x_.data() + base;
    const double* b = b_ + base;
    const float* inv = inv_diag_.data() + base;
    // Cells off the unknowns have inv = 0 (and zero faces), so they stay 0 without a branch.
    int i = (colour + j + k) & 1;
    if (i == 0) {
      x[0] =
          (static_cast<float>(b[0]) + (last > 0 ? r.sum<false, true>(0) : r.sum<false, false>(0))) *
          inv[0];
      i = 2;
    }
    GHPF_IVDEP
    for (; i < last; i += 2) x[i] = (static_cast<float>(b[i]) + r.sum<true, true>(i)) * inv[i];
    if (i == last) x[i] = (static_cast<float>(b[i]) + r.sum<true, false>(i)) * inv[i];
  }
}

void FineLevel::presmooth(std::span<const double> r) {
  b_ = r.data();
  const int rows = ny_ * nz_;
#pragma omp parallel for schedule(static) if (cells() > kParallelMin)
  for (int row = 0; row < rows; ++row) {
    const int j = row % ny_, k = row / ny_;
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
    const double* rr = r.data() + base;
    float* x = x_.data() + base;
    const float* inv = inv_diag_.data() + base;
    for (int i = 0; i < nx_; ++i) x[i] = 0.0f;
    // Red cells from x = 0 see only zero neighbours: x = b / d exactly.
    GHPF_IVDEP
    for (int i = (j + k) & 1; i < nx_; i += 2) x[i] = static_cast<float>(rr[i]) * inv[i];
  }
  sweep(1);
}

void FineLevel::postsmooth(std::span<double> z) {
  sweep(1);
  // The last red half-sweep, then z = x row by row while the row is in cache (a strided loop
  // and a plain conversion: fewer instructions than one loop that picks by colour).
  const int rows = ny_ * nz_;
  const int last = nx_ - 1;
#pragma omp parallel for schedule(static) if (cells() > kParallelMin)
  for (int row = 0; row < rows; ++row) {
    const int j = row % ny_, k = row / ny_;
    const RowStencil r = row_stencil(x_, j, k);
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
    float* x = x_.data() + base;
    const double* b = b_ + base;
    const float* inv = inv_diag_.data() + base;
    int i = (j + k) & 1;
    if (i == 0) {
      x[0] =
          (static_cast<float>(b[0]) + (last > 0 ? r.sum<false, true>(0) : r.sum<false, false>(0))) *
          inv[0];
      i = 2;
    }
    GHPF_IVDEP
    for (; i < last; i += 2) x[i] = (static_cast<float>(b[i]) + r.sum<true, true>(i)) * inv[i];
    if (i == last) x[i] = (static_cast<float>(b[i]) + r.sum<true, false>(i)) * inv[i];
    double* out = z.data() + base;
    for (int c = 0; c < nx_; ++c) out[c] = x[c];
  }
}

void FineLevel::restrict_residual(std::span<float> rc) {
  const double* b = b_;
  const std::span<const float> x = x_;
  std::fill(rc.begin(), rc.end(), 0.0f);
  // Most aggregates lie inside 2 x 2 (x 2) blocks, so a thread that owns whole rows of blocks
  // owns them; those that span two rows (crosses_) are added after the rows, one cell at a time.
  const int block_rows = (ny_ + 1) / 2 * ((nz_ + 1) / 2);
  const int by = (ny_ + 1) / 2;
  const bool keep = !r_.empty();
#pragma omp parallel for schedule(static) if (cells() > kParallelMin)
  for (int br = 0; br < block_rows; ++br) {
    const int j0 = 2 * (br % by), k0 = 2 * (br / by);
    std::vector<float> res(static_cast<std::size_t>(nx_));
    for (int k = k0; k < std::min(k0 + 2, nz_); ++k) {
      for (int j = j0; j < std::min(j0 + 2, ny_); ++j) {
        const std::size_t base = (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) +
                                  static_cast<std::size_t>(j)) *
                                 static_cast<std::size_t>(nx_);
        // Flux form, b - sum g (x_c - x_n), exact for a constant x (see mg_levels.cpp
        // multiply); the Dirichlet part is added below. First the row's residuals (a loop
        // without branches), then their sums into the aggregates.
        const RowStencil st = row_stencil(x, j, k);
        const double* bb = b + base;
        const int last = nx_ - 1;
        if (last == 0) {
          res[0] = static_cast<float>(bb[0]) + st.flux<false, false>(0);
        } else {
          res[0] = static_cast<float>(bb[0]) + st.flux<false, true>(0);
          inner_residuals(st.x, st.e, st.xs, st.gs, st.xn, st.gn, st.xd, st.gd, st.xu, st.gu, bb,
                          res.data(), last);
          res[last] = static_cast<float>(bb[last]) + st.flux<true, false>(last);
        }
        for (int i = 0; i < nx_; ++i) {
          const std::size_t c = base + static_cast<std::size_t>(i);
          if (inv_diag_[c] == 0.0f) continue;
          const float r = res[i];
          const Index a = aggregate_[c];
          if (a != kNoAggregate) {
            if (!crosses_[a]) rc[a] += r;
          } else if (keep) {
            r_[c] = r;
          }
        }
      }
    }
  }
  const std::size_t sx = static_cast<std::size_t>(nx_);
  for (const Index cell : crossing_) {
    const std::size_t c = cell;
    const int i = static_cast<int>(c % sx), j = static_cast<int>(c / sx % ny_),
              k = static_cast<int>(c / layer_);
    const float xc = x[c];
    auto difference = [&](std::size_t d) { return x[d] - xc; };
    rc[aggregate_[c]] += static_cast<float>(b[c]) + neighbour_sum(c, i, j, k, difference);
  }
  for (const auto& [c, e] : extra_) {
    const Index a = aggregate_[c];
    const float r = -e * x[c];
    if (a != kNoAggregate) {
      rc[a] += r;
    } else {
      r_[c] += r;
    }
  }
  // An eliminated cell passes r g_cn / d_c to each neighbour's aggregate (P^T); few cells.
  for (const Index e : eliminated_) {
    const std::size_t c = e;
    const int i = static_cast<int>(c % sx), j = static_cast<int>(c / sx % ny_),
              k = static_cast<int>(c / layer_);
    const float w = r_[c] * inv_diag_[c];
    auto push = [&](std::size_t d, float g) {
      const Index a = aggregate_[d];
      if (g > 0.0f && a != kNoAggregate) rc[a] += g * w;
    };
    if (i > 0) push(c - 1, east_[c - 1]);
    if (i + 1 < nx_) push(c + 1, east_[c]);
    if (j > 0) push(c - sx, north_[c - sx]);
    if (j + 1 < ny_) push(c + sx, north_[c]);
    if (!up_.empty()) {
      if (k > 0) push(c - layer_, up_[c - layer_]);
      if (k + 1 < nz_) push(c + layer_, up_[c]);
    }
  }
}

void FineLevel::prolong_add(std::span<const float> e) {
  const int rows = ny_ * nz_;
  const std::span<float> x = x_;
  auto correction = [&](std::size_t d) {
    const Index a = aggregate_[d];
    return a == kNoAggregate ? 0.0f : e[a];
  };
#pragma omp parallel for schedule(static) if (cells() > kParallelMin)
  for (int row = 0; row < rows; ++row) {
    const int j = row % ny_, k = row / ny_;
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
    for (int i = 0; i < nx_; ++i) {
      const std::size_t c = base + static_cast<std::size_t>(i);
      const Index a = aggregate_[c];
      if (a != kNoAggregate) {
        x[c] += e[a];
      } else if (inv_diag_[c] != 0.0f) {
        x[c] += neighbour_sum(c, i, j, k, correction) * inv_diag_[c];
      }
    }
  }
}

}  // namespace ghpf::detail::mg
