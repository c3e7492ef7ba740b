// SPDX-License-Identifier: Apache-2.0
#include "ghpf/stencil.hpp"

#include <cmath>

namespace ghpf {

double StencilSystem::diagonal(std::size_t c) const {
  const std::size_t n = static_cast<std::size_t>(nx);
  const std::size_t i = c % n;
  const std::size_t j = c / n;
  double d = diag_extra[c] + east[c] + north[c];
  if (i > 0) d += east[c - 1];
  if (j > 0) d += north[c - n];
  return d;
}

namespace {

// One row of A x: the 5-point flux balance of eq. (10) in finite-volume form.
inline double row_product(const StencilSystem& a, std::span<const double> x, int i, int j) {
  const std::size_t n = static_cast<std::size_t>(a.nx);
  const std::size_t c = static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i);
  const double xc = x[c];
  double y = a.diag_extra[c] * xc;
  y += a.east[c] * (xc - (i + 1 < a.nx ? x[c + 1] : xc));
  y += a.north[c] * (xc - (j + 1 < a.ny ? x[c + n] : xc));
  if (i > 0) y += a.east[c - 1] * (xc - x[c - 1]);
  if (j > 0) y += a.north[c - n] * (xc - x[c - n]);
  return y;
}

}  // namespace

void apply(const StencilSystem& a, std::span<const double> x, std::span<double> y) {
#pragma omp parallel for schedule(static)
  for (int j = 0; j < a.ny; ++j) {
    for (int i = 0; i < a.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(a.nx) +
                            static_cast<std::size_t>(i);
      y[c] = a.unknown[c] ? row_product(a, x, i, j) : 0.0;
    }
  }
}

void residual(const StencilSystem& a, std::span<const double> b, std::span<const double> x,
              std::span<double> r) {
#pragma omp parallel for schedule(static)
  for (int j = 0; j < a.ny; ++j) {
    for (int i = 0; i < a.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(a.nx) +
                            static_cast<std::size_t>(i);
      r[c] = a.unknown[c] ? b[c] - row_product(a, x, i, j) : 0.0;
    }
  }
}

double norm_unknowns(const StencilSystem& a, std::span<const double> v) {
  double s = 0.0;
  const std::size_t n = a.size();
#pragma omp parallel for reduction(+ : s) schedule(static)
  for (std::size_t c = 0; c < n; ++c) {
    if (a.unknown[c]) s += v[c] * v[c];
  }
  return std::sqrt(s);
}

}  // namespace ghpf
