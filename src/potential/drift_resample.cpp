// SPDX-License-Identifier: Apache-2.0
// Resampling a rectilinear source (NetCDF, CSV, a coarse .npy) onto the map's cell centres.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf {

namespace {

struct Bracket {
  std::size_t lo = 0;
  std::size_t hi = 0;
  double t = 0.0;  ///< weight of hi
};

// Where s falls on the axis. Up to half an edge spacing outside holds the edge value (the source
// cell around its outer sample); a periodic axis wraps and interpolates across the seam.
std::optional<Bracket> bracket(const std::vector<double>& axis, double s, double period) {
  const std::size_t n = axis.size();
  if (n == 1) return Bracket{};
  if (period > 0.0) {
    s = axis.front() + std::fmod(s - axis.front(), period);
    if (s < axis.front()) s += period;
    if (s > axis.back()) {
      const double span = axis.front() + period - axis.back();
      return Bracket{n - 1, 0, span > 0.0 ? (s - axis.back()) / span : 0.0};
    }
  }
  // A relative slack of 1e-9 keeps a centre that lies on the edge by construction inside.
  const double slack = 1e-9 * (std::fabs(axis.back()) + std::fabs(axis.front()) + 1.0);
  if (s < axis.front()) {
    if (axis.front() - s > 0.5 * (axis[1] - axis[0]) + slack) return std::nullopt;
    return Bracket{0, 0, 0.0};
  }
  if (s > axis.back()) {
    if (s - axis.back() > 0.5 * (axis[n - 1] - axis[n - 2]) + slack) return std::nullopt;
    return Bracket{n - 1, n - 1, 0.0};
  }
  const auto it = std::upper_bound(axis.begin(), axis.end(), s);
  const std::size_t hi = std::min(static_cast<std::size_t>(it - axis.begin()), n - 1);
  const std::size_t lo = hi - 1;
  return Bracket{lo, hi, (s - axis[lo]) / (axis[hi] - axis[lo])};
}

[[noreturn]] void uncovered(std::string_view what, const char* axis_name,
                            const std::vector<double>& axis, double s, CellIndex c) {
  std::ostringstream msg;
  msg << what << ": the drift grid covers " << axis_name << " in [" << axis.front() << ", "
      << axis.back() << "] but map cell (" << c.i << ", " << c.j << ") lies at " << axis_name
      << " = " << s << "; it does not cover the map";
  throw Error(ErrorCode::kInvalidProblem, msg.str());
}

void check_axis(const std::vector<double>& axis, const char* name, std::string_view what) {
  if (axis.empty()) {
    throw Error(ErrorCode::kFormat,
                std::string(what) + ": the drift grid's " + name + " axis is empty");
  }
  for (std::size_t k = 0; k < axis.size(); ++k) {
    if (!std::isfinite(axis[k]) || (k > 0 && !(axis[k] > axis[k - 1]))) {
      throw Error(ErrorCode::kFormat, std::string(what) + ": the drift grid's " + name +
                                          " coordinates must be finite and strictly increasing "
                                          "(at index " +
                                          std::to_string(k) + ")");
    }
  }
}

}  // namespace

void validate_sampled_drift(const SampledDrift& source, std::string_view what) {
  check_axis(source.xs, "x", what);
  check_axis(source.ys, "y", what);
  if (source.values.size() != source.xs.size() * source.ys.size()) {
    throw Error(ErrorCode::kFormat, std::string(what) + ": drift grid of " +
                                        std::to_string(source.xs.size()) + " x " +
                                        std::to_string(source.ys.size()) + " points holds " +
                                        std::to_string(source.values.size()) + " vectors");
  }
  for (std::size_t k = 0; k < source.values.size(); ++k) {
    const Vec2 v = source.values[k];
    if (std::isfinite(v.x) && std::isfinite(v.y)) continue;
    std::ostringstream msg;
    msg << what << ": drift at x = " << source.xs[k % source.xs.size()]
        << ", y = " << source.ys[k / source.xs.size()] << " is not finite (" << v.x << ", " << v.y
        << ")";
    throw Error(ErrorCode::kInvalidMap, msg.str());
  }
}

DriftField resample_drift(const SampledDrift& source, const GridGeometry& map, AxisMap x, AxisMap y,
                          std::string_view what) {
  validate_sampled_drift(source, what);
  const std::size_t nsx = source.xs.size();
  DriftField out(map);
  // Columns and rows bracket independently: find each once.
  std::vector<Bracket> bx(static_cast<std::size_t>(map.nx));
  for (int i = 0; i < map.nx; ++i) {
    const double s = x(map.cell_center({i, 0}).x);
    const auto b = bracket(source.xs, s, source.x_period);
    if (!b) uncovered(what, "x", source.xs, s, {i, 0});
    bx[static_cast<std::size_t>(i)] = *b;
  }
  for (int j = 0; j < map.ny; ++j) {
    const double s = y(map.cell_center({0, j}).y);
    const auto by = bracket(source.ys, s, 0.0);
    if (!by) uncovered(what, "y", source.ys, s, {0, j});
    for (int i = 0; i < map.nx; ++i) {
      const Bracket& b = bx[static_cast<std::size_t>(i)];
      auto v = [&](std::size_t col, std::size_t row) { return source.values[row * nsx + col]; };
      const Vec2 south = (1.0 - b.t) * v(b.lo, by->lo) + b.t * v(b.hi, by->lo);
      const Vec2 north = (1.0 - b.t) * v(b.lo, by->hi) + b.t * v(b.hi, by->hi);
      out(i, j) = (1.0 - by->t) * south + by->t * north;
    }
  }
  return out;
}

}  // namespace ghpf
