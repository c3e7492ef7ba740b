// SPDX-License-Identifier: Apache-2.0
#include "ghpf/solver/stencil.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/ordered_sum.hpp"
#include "solver/parallel_threshold.hpp"
#include "solver/pcg.hpp"

namespace ghpf {

double StencilSystem::diagonal(std::size_t c) const {
  const std::size_t n = static_cast<std::size_t>(nx);
  const std::size_t i = c % n;
  const std::size_t j = (c / n) % static_cast<std::size_t>(ny);
  double d = diag_extra[c] + east[c] + north[c];
  if (i > 0) d += east[c - 1];
  if (j > 0) d += north[c - n];
  if (has_up()) {
    const std::size_t s = layer();
    d += up[c];
    if (c >= s) d += up[c - s];
  }
  return d;
}

namespace {

// (A x)_c for the cells [i0, i1) of one row, none of them at the row's ends (see row_products
// for the pointers). Only y is written and no input aliases it: restrict lets the loop
// vectorise.
template <bool kUp>
void inner_products(const double* __restrict xr, const double* __restrict ge,
                    const double* __restrict gn, const double* __restrict ex,
                    const std::uint8_t* __restrict un, const double* __restrict xn,
                    const double* __restrict xs, const double* __restrict gs,
                    const double* __restrict xu, const double* __restrict gu,
                    const double* __restrict xd, const double* __restrict gd, double* __restrict y,
                    int i0, int i1) {
  for (int i = i0; i < i1; ++i) {
    const double xc = xr[i];
    double v = ex[i] * xc;
    v += ge[i] * (xc - xr[i + 1]);
    v += gn[i] * (xc - xn[i]);
    v += ge[i - 1] * (xc - xr[i - 1]);
    v += gs[i] * (xc - xs[i]);
    if constexpr (kUp) {
      v += gu[i] * (xc - xu[i]);
      v += gd[i] * (xc - xd[i]);
    }
    // un[i] ? v : 0.0 as a mask (a branch here kept the loop from vectorising).
    const std::uint64_t keep = 0 - static_cast<std::uint64_t>(un[i] != 0);
    y[i] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) & keep);
  }
}

// y_c = (A x)_c for the cells [i0, i1) of grid row `row` (j = row % ny, k = row / ny): the
// 5-point (7-point) flux balance of eq. (10) in finite-volume form, 0 off the unknowns. A
// missing neighbour (the map's edge) is this cell's own x, so its term is exactly 0 and the
// row's inner cells need no test; `zeros` (nx zero faces) stands for the missing lower row or
// layer. The terms are added in the order east, north, west, south (up, down).
void row_products(const StencilSystem& a, std::span<const double> x, const double* zeros, int row,
                  int i0, int i1, std::span<double> y_all) {
  const int nx = a.nx;
  const std::size_t sx = static_cast<std::size_t>(nx);
  const int j = row % a.ny, k = row / a.ny;
  const std::size_t base = static_cast<std::size_t>(row) * sx;
  const double* xr = x.data() + base;
  const double* ge = a.east.data() + base;
  const double* gn = a.north.data() + base;
  const double* ex = a.diag_extra.data() + base;
  const std::uint8_t* un = a.unknown.data() + base;
  double* y = y_all.data() + base;
  const double* xn = j + 1 < a.ny ? xr + sx : xr;
  const double* xs = j > 0 ? xr - sx : xr;
  const double* gs = j > 0 ? gn - sx : zeros;
  const bool up = a.has_up();
  const std::size_t layer = a.layer();
  const double* gu = up ? a.up.data() + base : zeros;
  const double* xu = up && k + 1 < a.nz ? xr + layer : xr;
  const double* xd = up && k > 0 ? xr - layer : xr;
  const double* gd = up && k > 0 ? gu - layer : zeros;
  auto cell = [&](int i, double xw, double gw, double xe) {
    const double xc = xr[i];
    double v = ex[i] * xc;
    v += ge[i] * (xc - xe);
    v += gn[i] * (xc - xn[i]);
    v += gw * (xc - xw);
    v += gs[i] * (xc - xs[i]);
    if (up) {
      v += gu[i] * (xc - xu[i]);
      v += gd[i] * (xc - xd[i]);
    }
    return un[i] ? v : 0.0;
  };
  int i = i0;
  if (i == 0 && i < i1) {
    y[0] = cell(0, xr[0], 0.0, nx > 1 ? xr[1] : xr[0]);
    ++i;
  }
  const int inner_end = std::max(i, std::min(i1, nx - 1));
  if (up) {
    inner_products<true>(xr, ge, gn, ex, un, xn, xs, gs, xu, gu, xd, gd, y, i, inner_end);
  } else {
    inner_products<false>(xr, ge, gn, ex, un, xn, xs, gs, xu, gu, xd, gd, y, i, inner_end);
  }
  i = inner_end;
  if (i < i1) {  // i == nx - 1 > 0
    y[i] = cell(i, xr[i - 1], ge[i - 1], xr[i]);
  }
}

// Calls row_products over every row (y = A x), rows split across threads, then after(row) on
// each row once its products are in y.
template <class After>
void for_each_row(const StencilSystem& a, std::span<const double> x, std::span<double> y,
                  After&& after) {
  const int rows = a.ny * a.nz;
  const std::vector<double> zeros(static_cast<std::size_t>(a.nx), 0.0);
#pragma omp parallel for schedule(static) if (a.size() > detail::kParallelMin)
  for (int row = 0; row < rows; ++row) {
    row_products(a, x, zeros.data(), row, 0, a.nx, y);
    after(row);
  }
}

}  // namespace

void apply(const StencilSystem& a, std::span<const double> x, std::span<double> y) {
  for_each_row(a, x, y, [](int) {});
}

void residual(const StencilSystem& a, std::span<const double> b, std::span<const double> x,
              std::span<double> r) {
  const std::size_t nx = static_cast<std::size_t>(a.nx);
  for_each_row(a, x, r, [&](int row) {
    const std::size_t base = static_cast<std::size_t>(row) * nx;
    for (std::size_t c = base; c < base + nx; ++c) r[c] = a.unknown[c] ? b[c] - r[c] : 0.0;
  });
}

double norm_unknowns(const StencilSystem& a, std::span<const double> v) {
  const std::size_t n = a.size();
  const double s = detail::ordered_sums<1>(n, n > detail::kParallelMin,
                                           [&](std::size_t c, std::array<double, 1>& acc) {
                                             if (a.unknown[c]) acc[0] += v[c] * v[c];
                                           })[0];
  return std::sqrt(s);
}

namespace detail {

double apply_dot(const StencilSystem& a, std::span<const double> x, std::span<double> y) {
  const std::size_t n = a.size();
  const std::size_t nx = static_cast<std::size_t>(a.nx);
  const std::vector<double> zeros(nx, 0.0);
  // The cells of [begin, end) in index order, row piece by row piece; the sum of x.y over them
  // in the same order as dot(x, y) (ordered_sums), so the same bits.
  auto range = [&](std::size_t begin, std::size_t end, double& acc) {
    for (std::size_t c = begin; c < end;) {
      const std::size_t row = c / nx, row_end = std::min(end, (row + 1) * nx);
      const std::size_t i0 = c - row * nx;
      row_products(a, x, zeros.data(), static_cast<int>(row), static_cast<int>(i0),
                   static_cast<int>(row_end - row * nx), y);
      for (std::size_t d = c; d < row_end; ++d) acc += x[d] * y[d];
      c = row_end;
    }
  };
  if (!(n > kParallelMin)) {
    double acc = 0.0;
    range(0, n, acc);
    return acc;
  }
  std::array<double, kSumBlocks> partial{};
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < kSumBlocks; ++b) {
    double acc = 0.0;
    range(n * b / kSumBlocks, n * (b + 1) / kSumBlocks, acc);
    partial[b] = acc;
  }
  double total = 0.0;
  for (const double p : partial) total += p;
  return total;
}

}  // namespace detail

}  // namespace ghpf
