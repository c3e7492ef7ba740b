// SPDX-License-Identifier: Apache-2.0
#include "ghpf/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace ghpf {

namespace {

// P of the cell holding grid point g; 0 outside the map.
double fitness_at(const FitnessMap& p, Vec2 g) {
  const std::optional<CellIndex> c = p.geometry().cell_at_grid(g);
  return c ? p[*c] : 0.0;
}

// Adds the exact integral of 1/P ds along one segment (grid coordinates in, metres out): P is
// constant per cell, so the segment is cut where it crosses a cell boundary.
void integrate_segment(const FitnessMap& p, Vec2 a, Vec2 b, double resolution, PathMetrics& m) {
  const double seg_len = norm(b - a) * resolution;
  for (const SegmentPiece& piece : segment_pieces(a, b)) {
    const double len = piece.fraction * seg_len;
    if (len <= 0.0) continue;
    const double pv = fitness_at(p, piece.mid);
    m.min_fitness = std::min(m.min_fitness, pv);
    m.risk += pv > 0.0 ? len / pv : std::numeric_limits<double>::infinity();
  }
  m.length += seg_len;
}

}  // namespace

std::vector<SegmentPiece> segment_pieces(Vec2 a, Vec2 b) {
  std::vector<double> cuts{0.0, 1.0};
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double from = axis == 0 ? a.x : a.y;
    const double delta = axis == 0 ? d.x : d.y;
    if (delta == 0.0) continue;
    const double lo = std::min(from, from + delta);
    const double hi = std::max(from, from + delta);
    for (double line = std::ceil(lo); line < hi; line += 1.0) {
      const double t = (line - from) / delta;
      if (t > 0.0 && t < 1.0) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<SegmentPiece> pieces;
  pieces.reserve(cuts.size() - 1);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double fraction = cuts[k + 1] - cuts[k];
    if (fraction <= 0.0) continue;
    pieces.push_back({a + (0.5 * (cuts[k] + cuts[k + 1])) * d, fraction});
  }
  return pieces;
}

PathMetrics evaluate_path(const FitnessMap& p, std::span<const Vec2> path) {
  PathMetrics m;
  m.points = path.size();
  const GridGeometry& g = p.geometry();
  if (path.size() == 1) m.min_fitness = fitness_at(p, g.world_to_grid(path[0]));
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    integrate_segment(p, g.world_to_grid(path[k]), g.world_to_grid(path[k + 1]), g.resolution, m);
  }
  // Turning between consecutive non-degenerate segments; curvature = angle / mean length.
  Vec2 prev{};
  double prev_len = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec2 d = path[k + 1] - path[k];
    const double len = norm(d);
    if (len <= 0.0) continue;
    if (prev_len > 0.0) {
      const double cross = prev.x * d.y - prev.y * d.x;
      const double angle = std::abs(std::atan2(cross, dot(prev, d)));
      m.total_turning += angle;
      m.max_curvature = std::max(m.max_curvature, angle / (0.5 * (len + prev_len)));
    }
    prev = d;
    prev_len = len;
  }
  return m;
}

}  // namespace ghpf
