// SPDX-License-Identifier: Apache-2.0
#include "ghpf/potential/drift_field.hpp"

#include <algorithm>
#include <array>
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

template <int D>
void validate_drift(const BasicDriftField<D>& drift, std::string_view source) {
  const Geometry<D>& g = drift.geometry();
  bool empty = false;
  for (int axis = 0; axis < D; ++axis) empty = empty || g.extent(axis) <= 0;
  if (drift.size() != g.cell_count() || empty) {
    throw Error(ErrorCode::kFormat, std::string(source) + ": empty drift or size mismatch");
  }
  for (std::size_t k = 0; k < drift.size(); ++k) {
    const Vec<D> v = drift.storage()[k];
    bool finite = true;
    for (int axis = 0; axis < D; ++axis) finite = finite && std::isfinite(v[axis]);
    if (finite) continue;
    std::ostringstream msg;
    msg << source << ": drift at " << kCellWord<D> << ' ' << index_text(g.cell_of_index(k))
        << " is not finite (";
    for (int axis = 0; axis < D; ++axis) msg << (axis > 0 ? ", " : "") << v[axis];
    msg << ") m/s";
    throw Error(ErrorCode::kInvalidMap, msg.str());
  }
}

template <int D>
double max_speed(const BasicDriftField<D>& drift) {
  double m = 0.0;
  for (const Vec<D>& v : drift.values()) m = std::max(m, norm(v));
  return m;
}

template <int D>
Vec<D> drift_at(const BasicDriftField<D>& drift, const std::type_identity_t<Vec<D>>& point) {
  const Geometry<D>& g = drift.geometry();
  const Vec<D> q = g.world_to_grid(point);
  // Per axis the two cell centres around the point and the weight of the upper one. Centres sit
  // at half-integers; clamping to the outermost centres holds the edge values in the outer halves.
  Index<D> lo{};
  Index<D> hi{};
  Vec<D> t{};
  for (int axis = 0; axis < D; ++axis) {
    const int n = g.extent(axis);
    const double s = std::clamp(q[axis] - 0.5, 0.0, static_cast<double>(n - 1));
    lo[axis] = std::min(static_cast<int>(s), std::max(n - 2, 0));
    hi[axis] = std::min(lo[axis] + 1, n - 1);
    t[axis] = s - lo[axis];
  }
  // The 2^D corners, bit a of the slot choosing hi along axis a; then interpolate along x (pairs
  // of slots), then y, then z: in 2D exactly south/north along x, then between them along y.
  constexpr int kCorners = 1 << D;
  std::array<Vec<D>, kCorners> v{};
  for (int corner = 0; corner < kCorners; ++corner) {
    Index<D> c{};
    for (int axis = 0; axis < D; ++axis) c[axis] = (corner >> axis) & 1 ? hi[axis] : lo[axis];
    v[static_cast<std::size_t>(corner)] = drift[c];
  }
  for (int axis = 0, left = kCorners; axis < D; ++axis) {
    left /= 2;
    for (int m = 0; m < left; ++m) {
      const auto a = static_cast<std::size_t>(2 * m);
      v[static_cast<std::size_t>(m)] = (1.0 - t[axis]) * v[a] + t[axis] * v[a + 1];
    }
  }
  return v[0];
}

template <int D>
BasicDriftField<D> uniform_drift(const Geometry<D>& geometry,
                                 const std::type_identity_t<Vec<D>>& velocity) {
  return BasicDriftField<D>(geometry, velocity);
}

template <int D>
BasicDriftField<D> vortex_drift(const Geometry<D>& g, Rotation rotation, double strength) {
  const Vec<D> centre = 0.5 * (g.lower_corner() + g.upper_corner());
  const double radius = 0.5 * std::min(g.nx, g.ny) * g.resolution;
  const double omega = (rotation == Rotation::kCounterClockwise ? 1.0 : -1.0) * strength / radius;
  BasicDriftField<D> d(g);
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Vec<D> r = g.cell_center(g.cell_of_index(k)) - centre;
    Vec<D> psi{};  // z stays 0: the rotation is about the vertical axis
    psi.x = -omega * r.y;
    psi.y = omega * r.x;
    d.storage()[k] = psi;
  }
  return d;
}

template <int D>
double default_correlation_length(const Geometry<D>& g) {
  return 0.1 * std::min(g.nx, g.ny) * g.resolution;
}

template <int D>
std::vector<double> gaussian_smooth(std::span<const double> values, const Geometry<D>& g,
                                    double sigma_cells) {
  std::vector<double> out(values.begin(), values.end());
  bool empty = false;
  for (int axis = 0; axis < D; ++axis) empty = empty || g.extent(axis) <= 0;
  if (!(sigma_cells > 0.0) || empty) return out;
  const std::vector<double> w = gaussian_kernel(sigma_cells);
  const int radius = static_cast<int>(w.size() / 2);
  std::vector<double> tmp(out.size());
  // One 1D convolution per axis (separable), mirrored at both ends of every line.
  for (int axis = 0; axis < D; ++axis) {
    const int n = g.extent(axis);
    const std::size_t stride = g.stride(axis);
    for (std::size_t c = 0; c < out.size(); ++c) {
      const int at = g.cell_of_index(c)[axis];
      const std::size_t line = c - static_cast<std::size_t>(at) * stride;
      double s = 0.0;
      for (int t = -radius; t <= radius; ++t) {
        s += w[static_cast<std::size_t>(t + radius)] *
             out[line + static_cast<std::size_t>(mirror(at + t, n)) * stride];
      }
      tmp[c] = s;
    }
    out.swap(tmp);
  }
  return out;
}

std::vector<double> gaussian_smooth(std::span<const double> values, int nx, int ny,
                                    double sigma_cells) {
  GridGeometry g;
  g.nx = nx;
  g.ny = ny;
  return gaussian_smooth(values, g, sigma_cells);
}

template <int D>
BasicDriftField<D> random_drift(const Geometry<D>& g, std::uint64_t seed, double correlation_m) {
  const double length = correlation_m > 0.0 ? correlation_m : default_correlation_length(g);
  NormalSource normal(seed);
  // One array per component; the draws go cell by cell, x then y (then z): a map's field is the
  // one it always was.
  std::array<std::vector<double>, D> component;
  for (std::vector<double>& c : component) c.resize(g.cell_count());
  for (std::size_t k = 0; k < g.cell_count(); ++k) {
    for (std::vector<double>& c : component) c[k] = normal.next();
  }
  // White noise convolved with a Gaussian of deviation sigma has correlation exp(-r^2/(4 sigma^2)).
  const double sigma_cells = 0.5 * length / g.resolution;
  for (std::vector<double>& c : component) c = gaussian_smooth(c, g, sigma_cells);
  BasicDriftField<D> d(g);
  for (std::size_t k = 0; k < d.size(); ++k) {
    for (int axis = 0; axis < D; ++axis) d.storage()[k][axis] = component[axis][k];
  }
  const double largest = max_speed(d);
  const double scale = largest > 0.0 ? 1.0 / largest : 0.0;
  for (Vec<D>& v : d.storage()) v = scale * v;
  return d;
}

#define GHPF_INSTANTIATE_DRIFT_FIELD(D)                                                        \
  template void validate_drift<D>(const BasicDriftField<D>&, std::string_view);                \
  template double max_speed<D>(const BasicDriftField<D>&);                                     \
  template Vec<D> drift_at<D>(const BasicDriftField<D>&, const Vec<D>&);                       \
  template BasicDriftField<D> uniform_drift<D>(const Geometry<D>&, const Vec<D>&);             \
  template BasicDriftField<D> vortex_drift<D>(const Geometry<D>&, Rotation, double);           \
  template double default_correlation_length<D>(const Geometry<D>&);                           \
  template std::vector<double> gaussian_smooth<D>(std::span<const double>, const Geometry<D>&, \
                                                  double);                                     \
  template BasicDriftField<D> random_drift<D>(const Geometry<D>&, std::uint64_t, double);
GHPF_INSTANTIATE_DRIFT_FIELD(2)
GHPF_INSTANTIATE_DRIFT_FIELD(3)
#undef GHPF_INSTANTIATE_DRIFT_FIELD

}  // namespace ghpf
