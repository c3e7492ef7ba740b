// SPDX-License-Identifier: Apache-2.0
#include "ghpf/potential/drift_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "ghpf/error.hpp"

namespace ghpf {

namespace {

// Mirror an index into [0, n) (..., 1, 0 | 0, 1, ..., n-1 | n-1, ...), for any distance out.
int mirror(int k, int n) {
  const int period = 2 * n;
  k %= period;
  if (k < 0) k += period;
  return k < n ? k : period - 1 - k;
}

std::vector<double> gaussian_kernel(double sigma) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int t = -radius; t <= radius; ++t) {
    const double value = std::exp(-0.5 * (t * t) / (sigma * sigma));
    w[static_cast<std::size_t>(t + radius)] = value;
    sum += value;
  }
  for (double& v : w) v /= sum;
  return w;
}

// Standard normal pairs by Box-Muller on mt19937_64: the same numbers on every standard library
// (std::normal_distribution is not specified bit for bit).
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : rng_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1]: 53 random bits, never 0, so the log is finite.
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace

void validate_drift(const DriftField& drift, std::string_view source) {
  const GridGeometry& g = drift.geometry();
  if (drift.size() != g.cell_count() || g.nx <= 0 || g.ny <= 0) {
    throw Error(ErrorCode::kFormat, std::string(source) + ": empty drift or size mismatch");
  }
  for (std::size_t k = 0; k < drift.size(); ++k) {
    const Vec2 v = drift.storage()[k];
    if (std::isfinite(v.x) && std::isfinite(v.y)) continue;
    const CellIndex c = g.cell_of_index(k);
    std::ostringstream msg;
    msg << source << ": drift at cell (" << c.i << ", " << c.j << ") is not finite (" << v.x << ", "
        << v.y << ") m/s";
    throw Error(ErrorCode::kInvalidMap, msg.str());
  }
}

double max_speed(const DriftField& drift) {
  double m = 0.0;
  for (const Vec2 v : drift.values()) m = std::max(m, norm(v));
  return m;
}

Vec2 drift_at(const DriftField& drift, Vec2 point) {
  const GridGeometry& g = drift.geometry();
  const Vec2 q = g.world_to_grid(point);
  // Cell centres sit at half-integers; clamp to the outermost centres (constant edge halves).
  const double gx = std::clamp(q.x - 0.5, 0.0, static_cast<double>(g.nx - 1));
  const double gy = std::clamp(q.y - 0.5, 0.0, static_cast<double>(g.ny - 1));
  const int i0 = std::min(static_cast<int>(gx), std::max(g.nx - 2, 0));
  const int j0 = std::min(static_cast<int>(gy), std::max(g.ny - 2, 0));
  const int i1 = std::min(i0 + 1, g.nx - 1);
  const int j1 = std::min(j0 + 1, g.ny - 1);
  const double tx = gx - i0;
  const double ty = gy - j0;
  const Vec2 south = (1.0 - tx) * drift(i0, j0) + tx * drift(i1, j0);
  const Vec2 north = (1.0 - tx) * drift(i0, j1) + tx * drift(i1, j1);
  return (1.0 - ty) * south + ty * north;
}

DriftField uniform_drift(const GridGeometry& geometry, Vec2 velocity) {
  return DriftField(geometry, velocity);
}

DriftField vortex_drift(const GridGeometry& g, Rotation rotation, double strength) {
  const Vec2 centre = 0.5 * (g.lower_corner() + g.upper_corner());
  const double radius = 0.5 * std::min(g.nx, g.ny) * g.resolution;
  const double omega = (rotation == Rotation::kCounterClockwise ? 1.0 : -1.0) * strength / radius;
  DriftField d(g);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const Vec2 r = g.cell_center({i, j}) - centre;
      d(i, j) = {-omega * r.y, omega * r.x};
    }
  }
  return d;
}

double default_correlation_length(const GridGeometry& g) {
  return 0.1 * std::min(g.nx, g.ny) * g.resolution;
}

std::vector<double> gaussian_smooth(std::span<const double> values, int nx, int ny,
                                    double sigma_cells) {
  std::vector<double> out(values.begin(), values.end());
  if (!(sigma_cells > 0.0) || nx <= 0 || ny <= 0) return out;
  const std::vector<double> w = gaussian_kernel(sigma_cells);
  const int radius = static_cast<int>(w.size() / 2);
  std::vector<double> tmp(out.size());
  auto at = [nx](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double s = 0.0;
      for (int t = -radius; t <= radius; ++t) {
        s += w[static_cast<std::size_t>(t + radius)] * out[at(mirror(i + t, nx), j)];
      }
      tmp[at(i, j)] = s;
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double s = 0.0;
      for (int t = -radius; t <= radius; ++t) {
        s += w[static_cast<std::size_t>(t + radius)] * tmp[at(i, mirror(j + t, ny))];
      }
      out[at(i, j)] = s;
    }
  }
  return out;
}

DriftField random_drift(const GridGeometry& g, std::uint64_t seed, double correlation_m) {
  const double length = correlation_m > 0.0 ? correlation_m : default_correlation_length(g);
  NormalSource normal(seed);
  std::vector<double> u(g.cell_count());
  std::vector<double> v(g.cell_count());
  for (std::size_t k = 0; k < u.size(); ++k) {
    u[k] = normal.next();
    v[k] = normal.next();
  }
  // White noise convolved with a Gaussian of deviation sigma has correlation exp(-r^2/(4 sigma^2)).
  const double sigma_cells = 0.5 * length / g.resolution;
  u = gaussian_smooth(u, g.nx, g.ny, sigma_cells);
  v = gaussian_smooth(v, g.nx, g.ny, sigma_cells);
  DriftField d(g);
  double largest = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) largest = std::max(largest, std::hypot(u[k], v[k]));
  const double scale = largest > 0.0 ? 1.0 / largest : 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) d.storage()[k] = {scale * u[k], scale * v[k]};
  return d;
}

}  // namespace ghpf
