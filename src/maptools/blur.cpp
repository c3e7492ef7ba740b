// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/blur.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "ghpf/error.hpp"

namespace ghpf::maptools {
namespace {

// Beyond this many cells of kernel radius the blur is a mistake (sigma in cells, not metres?).
constexpr double kMaxRadiusCells = 1e7;

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

// Half-sample mirror of index m into [0, n): ... 1 0 | 0 1 ... n-1 | n-1 n-2 ...
std::size_t mirror(long m, long n) {
  const long period = 2 * n;
  long r = m % period;
  if (r < 0) r += period;
  if (r >= n) r = period - 1 - r;
  return static_cast<std::size_t>(r);
}

// Weights folded over the mirror period 2n when the kernel is longer than it, so that the cost
// stays O(n) per output however wide the blur: w'[d] for offsets d in [-R', R'].
struct Kernel {
  long radius = 0;
  std::vector<double> w;  // w[k + radius]
};

Kernel folded(const std::vector<double>& w, long n) {
  const long radius = static_cast<long>(w.size() / 2);
  if (2 * radius + 1 <= 2 * n) return {radius, w};
  const long period = 2 * n;
  Kernel k{n, std::vector<double>(static_cast<std::size_t>(period + 1), 0.0)};
  // Offsets -n .. n-1 represent every residue mod 2n once; -n and n are the same residue, keep
  // the last slot (offset n) at zero.
  for (long d = -radius; d <= radius; ++d) {
    long r = (d + n) % period;
    if (r < 0) r += period;
    k.w[static_cast<std::size_t>(r)] += w[static_cast<std::size_t>(d + radius)];
  }
  return k;
}

// One 1D pass along rows (stride 1, count nx, lines ny) or columns (stride nx, count ny, lines nx).
// Each line is first copied into a buffer extended by the kernel radius on both sides with its
// mirror image, so the inner loop is a plain dot product (no index folding per tap).
void pass(std::vector<double>& data, std::size_t count, std::size_t stride, std::size_t lines,
          std::size_t line_step, const Kernel& kernel) {
  const long n = static_cast<long>(count);
  const long r = kernel.radius;
  std::vector<double> padded(count + 2 * static_cast<std::size_t>(r));
  for (std::size_t line = 0; line < lines; ++line) {
    const std::size_t base = line * line_step;
    for (long m = -r; m < n + r; ++m) {
      padded[static_cast<std::size_t>(m + r)] = data[base + mirror(m, n) * stride];
    }
    for (long i = 0; i < n; ++i) {
      // out_i = sum_d w[d] in[i - d]: with k = d + r, in[i - d] = padded[i + 2r - k].
      const double* window = padded.data() + i + 2 * r;
      double sum = 0.0;
      for (long k = 0; k <= 2 * r; ++k) sum += kernel.w[static_cast<std::size_t>(k)] * window[-k];
      data[base + static_cast<std::size_t>(i) * stride] = sum;
    }
  }
}

void blur_in_place(std::vector<double>& data, const GridGeometry& g, const std::vector<double>& w) {
  const auto nx = static_cast<std::size_t>(g.nx);
  const auto ny = static_cast<std::size_t>(g.ny);
  pass(data, nx, 1, ny, nx, folded(w, g.nx));
  pass(data, ny, nx, nx, 1, folded(w, g.ny));
}

// A weighted mean of values in [0, 1] lies in [0, 1]; rounding may step past 1 by an ulp.
std::vector<double> clamp_unit(std::vector<double> v) {
  for (double& x : v) {
    if (!is_unknown(x)) x = std::clamp(x, 0.0, 1.0);
  }
  return v;
}

}  // namespace

std::vector<double> gaussian_weights(double sigma_cells) {
  if (!(sigma_cells > 0.0) || !std::isfinite(sigma_cells)) {
    throw Error(ErrorCode::kUsage, "blur: sigma must be a positive number");
  }
  const double radius_cells = std::ceil(5.0 * sigma_cells);
  if (radius_cells > kMaxRadiusCells) {
    throw Error(ErrorCode::kUsage, "blur: sigma of " + std::to_string(sigma_cells) +
                                       " cells is absurdly wide (radius over 1e7 cells)");
  }
  const long radius = static_cast<long>(radius_cells);
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  double total = 0.0;
  for (long k = -radius; k <= radius; ++k) {
    // The difference of two CDFs loses digits far out on one side; use the side where the
    // values are small (the CDF is symmetric) so the tail weights stay accurate.
    const double a = (std::abs(k) - 0.5) / sigma_cells;
    const double b = (std::abs(k) + 0.5) / sigma_cells;
    const double wk = k == 0 ? 1.0 - 2.0 * normal_cdf(-b) : normal_cdf(-a) - normal_cdf(-b);
    w[static_cast<std::size_t>(k + radius)] = wk;
    total += wk;
  }
  for (double& v : w) v /= total;
  return w;
}

Layer gaussian_blur(const Layer& layer, double sigma_m) {
  const GridGeometry& g = layer.geometry();
  if (!(sigma_m > 0.0) || !std::isfinite(sigma_m)) {
    throw Error(ErrorCode::kUsage, "blur: --sigma must be a positive number of metres");
  }
  const std::vector<double> w = gaussian_weights(sigma_m / g.resolution);
  const std::size_t n = layer.size();
  std::vector<double> mass(n);
  std::vector<double> known(n);
  bool any_unknown = false;
  for (std::size_t k = 0; k < n; ++k) {
    const double p = layer.storage()[k];
    const bool unknown = is_unknown(p);
    any_unknown = any_unknown || unknown;
    mass[k] = unknown ? 0.0 : p;
    known[k] = unknown ? 0.0 : 1.0;
  }
  blur_in_place(mass, g, w);
  if (!any_unknown) return Layer(g, clamp_unit(std::move(mass)));

  blur_in_place(known, g, w);
  // Below this share of known weight the neighbourhood holds no known cell at all (the weights
  // that reach 5 sigma are about 1e-7 of the total; rounding is about 1e-16).
  constexpr double kNoKnownWeight = 1e-12;
  for (std::size_t k = 0; k < n; ++k) {
    mass[k] = known[k] > kNoKnownWeight ? mass[k] / known[k] : kUnknown;
  }
  return Layer(g, clamp_unit(std::move(mass)));
}

}  // namespace ghpf::maptools
