// SPDX-License-Identifier: Apache-2.0
#include "ghpf/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace ghpf {

namespace {

// P of the cell holding grid point g; 0 outside the grid.
template <int D>
double fitness_at(const Fitness<D>& p, const Vec<D>& g) {
  const std::optional<Index<D>> c = p.geometry().cell_at_grid(g);
  return c ? p[*c] : 0.0;
}

// The angle between consecutive segments d0 and d1, radians in [0, pi].
double turning_angle(const Vec2& d0, const Vec2& d1) {
  const double cross = d0.x * d1.y - d0.y * d1.x;
  return std::abs(std::atan2(cross, dot(d0, d1)));
}
double turning_angle(const Vec3& d0, const Vec3& d1) {
  return std::atan2(norm(cross(d0, d1)), dot(d0, d1));
}

// Adds one segment between grid points a and b to m: the exact integral of 1/P ds, its length
// and the smallest P it crosses.
template <int D>
void add_segment(const Fitness<D>& p, const Vec<D>& a, const Vec<D>& b, PathMetrics& m) {
  const double length = norm(b - a) * p.geometry().resolution;
  for (const SegmentPiece<D>& piece : segment_pieces(a, b)) {
    const double len = piece.fraction * length;
    if (len <= 0.0) continue;
    const double pv = fitness_at(p, piece.mid);
    m.min_fitness = std::min(m.min_fitness, pv);
    m.risk += pv > 0.0 ? len / pv : std::numeric_limits<double>::infinity();
  }
  m.length += length;
}

}  // namespace

template <int D>
std::vector<SegmentPiece<D>> segment_pieces(const Vec<D>& a, const Vec<D>& b) {
  // P is constant per cell, so the segment is cut where it crosses a cell boundary.
  std::vector<double> cuts{0.0, 1.0};
  const Vec<D> d = b - a;
  for (int axis = 0; axis < D; ++axis) {
    if (d[axis] == 0.0) continue;
    const double lo = std::min(a[axis], a[axis] + d[axis]);
    const double hi = std::max(a[axis], a[axis] + d[axis]);
    for (double line = std::ceil(lo); line < hi; line += 1.0) {
      const double t = (line - a[axis]) / d[axis];
      if (t > 0.0 && t < 1.0) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<SegmentPiece<D>> pieces;
  pieces.reserve(cuts.size() - 1);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double fraction = cuts[k + 1] - cuts[k];
    if (fraction <= 0.0) continue;
    pieces.push_back({a + (0.5 * (cuts[k] + cuts[k + 1])) * d, fraction});
  }
  return pieces;
}

template <int D>
PathMetrics evaluate_path(const Fitness<D>& p, std::span<const std::type_identity_t<Vec<D>>> path) {
  PathMetrics m;
  m.points = path.size();
  const Geometry<D>& g = p.geometry();
  if (path.size() == 1) m.min_fitness = fitness_at(p, g.world_to_grid(path[0]));
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    add_segment(p, g.world_to_grid(path[k]), g.world_to_grid(path[k + 1]), m);
  }
  // Turning between consecutive non-degenerate segments; curvature = angle / mean length.
  Vec<D> prev{};
  double prev_len = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec<D> d = path[k + 1] - path[k];
    const double len = norm(d);
    if (len <= 0.0) continue;
    if (prev_len > 0.0) {
      const double angle = turning_angle(prev, d);
      m.total_turning += angle;
      m.max_curvature = std::max(m.max_curvature, angle / (0.5 * (len + prev_len)));
    }
    prev = d;
    prev_len = len;
  }
  return m;
}

template std::vector<SegmentPiece<2>> segment_pieces<2>(const Vec<2>&, const Vec<2>&);
template std::vector<SegmentPiece<3>> segment_pieces<3>(const Vec<3>&, const Vec<3>&);
template PathMetrics evaluate_path<2>(const Fitness<2>&, std::span<const Vec<2>>);
template PathMetrics evaluate_path<3>(const Fitness<3>&, std::span<const Vec<3>>);

}  // namespace ghpf
