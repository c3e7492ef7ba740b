// SPDX-License-Identifier: Apache-2.0
#include "ghpf/solver/stencil.hpp"

#include <array>
#include <cmath>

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

// One row of A x: the 5-point (7-point) flux balance of eq. (10) in finite-volume form. Faces
// on the last column/row/layer are 0 by contract, so only the lower neighbours need a guard.
inline double row_product(const StencilSystem& a, std::span<const double> x, std::size_t c, int i,
                          int j, int k, bool up) {
  const std::size_t n = static_cast<std::size_t>(a.nx);
  const double xc = x[c];
  double y = a.diag_extra[c] * xc;
  y += a.east[c] * (xc - (i + 1 < a.nx ? x[c + 1] : xc));
  y += a.north[c] * (xc - (j + 1 < a.ny ? x[c + n] : xc));
  if (i > 0) y += a.east[c - 1] * (xc - x[c - 1]);
  if (j > 0) y += a.north[c - n] * (xc - x[c - n]);
  if (up) {
    const std::size_t s = a.layer();
    y += a.up[c] * (xc - (k + 1 < a.nz ? x[c + s] : xc));
    if (k > 0) y += a.up[c - s] * (xc - x[c - s]);
  }
  return y;
}

// Calls f(c, i, j, k) for every cell, rows (j, k) split across threads.
template <class F>
void for_each_cell(const StencilSystem& a, F&& f) {
  const int rows = a.ny * a.nz;
#pragma omp parallel for schedule(static) if (a.size() > detail::kParallelMin)
  for (int row = 0; row < rows; ++row) {
    const int j = row % a.ny;
    const int k = row / a.ny;
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(a.nx);
    for (int i = 0; i < a.nx; ++i) f(base + static_cast<std::size_t>(i), i, j, k);
  }
}

}  // namespace

void apply(const StencilSystem& a, std::span<const double> x, std::span<double> y) {
  const bool up = a.has_up();
  for_each_cell(a, [&](std::size_t c, int i, int j, int k) {
    y[c] = a.unknown[c] ? row_product(a, x, c, i, j, k, up) : 0.0;
  });
}

void residual(const StencilSystem& a, std::span<const double> b, std::span<const double> x,
              std::span<double> r) {
  const bool up = a.has_up();
  for_each_cell(a, [&](std::size_t c, int i, int j, int k) {
    r[c] = a.unknown[c] ? b[c] - row_product(a, x, c, i, j, k, up) : 0.0;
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
  const bool up = a.has_up();
  const std::size_t nx = static_cast<std::size_t>(a.nx), ny = static_cast<std::size_t>(a.ny);
  // The cells of [begin, end) in index order, their grid coordinates stepped along; the sum of
  // x.y over them in the same order as dot(x, y) (ordered_sums), so the same bits.
  auto range = [&](std::size_t begin, std::size_t end, double& acc) {
    if (begin >= end) return;
    std::size_t i = begin % nx, row = begin / nx;
    int j = static_cast<int>(row % ny), k = static_cast<int>(row / ny);
    for (std::size_t c = begin; c < end; ++c) {
      const double v = a.unknown[c] ? row_product(a, x, c, static_cast<int>(i), j, k, up) : 0.0;
      y[c] = v;
      acc += x[c] * v;
      if (++i == nx) {
        i = 0;
        if (++j == a.ny) {
          j = 0;
          ++k;
        }
      }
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
