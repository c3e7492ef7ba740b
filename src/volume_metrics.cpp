// SPDX-License-Identifier: Apache-2.0
#include "ghpf/volume_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace ghpf {

namespace {

double fitness_at(const FitnessVolume& p, Vec3 g) {
  const std::optional<VoxelIndex> c = p.geometry().voxel_at_grid(g);
  return c ? p[*c] : 0.0;
}

// The exact integral of 1/P ds along one segment (grid coordinates in, metres out): the segment
// is cut where it crosses a voxel face, and P is constant on each piece.
void integrate_segment(const FitnessVolume& p, Vec3 a, Vec3 b, double resolution, PathMetrics& m) {
  std::vector<double> cuts{0.0, 1.0};
  const Vec3 d = b - a;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) continue;
    const double lo = std::min(a[axis], b[axis]);
    const double hi = std::max(a[axis], b[axis]);
    for (double plane = std::ceil(lo); plane < hi; plane += 1.0) {
      const double t = (plane - a[axis]) / d[axis];
      if (t > 0.0 && t < 1.0) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  const double length = norm(d) * resolution;
  for (std::size_t n = 0; n + 1 < cuts.size(); ++n) {
    const double piece = (cuts[n + 1] - cuts[n]) * length;
    if (piece <= 0.0) continue;
    const double pv = fitness_at(p, a + (0.5 * (cuts[n] + cuts[n + 1])) * d);
    m.min_fitness = std::min(m.min_fitness, pv);
    m.risk += pv > 0.0 ? piece / pv : std::numeric_limits<double>::infinity();
  }
  m.length += length;
}

}  // namespace

PathMetrics evaluate_path(const FitnessVolume& p, std::span<const Vec3> path) {
  PathMetrics m;
  m.points = path.size();
  const VolumeGeometry& g = p.geometry();
  if (path.size() == 1) m.min_fitness = fitness_at(p, g.world_to_grid(path[0]));
  for (std::size_t n = 0; n + 1 < path.size(); ++n) {
    integrate_segment(p, g.world_to_grid(path[n]), g.world_to_grid(path[n + 1]), g.resolution, m);
  }
  Vec3 prev{};
  double prev_len = 0.0;
  for (std::size_t n = 0; n + 1 < path.size(); ++n) {
    const Vec3 d = path[n + 1] - path[n];
    const double len = norm(d);
    if (len <= 0.0) continue;
    if (prev_len > 0.0) {
      const double angle = std::atan2(norm(cross(prev, d)), dot(prev, d));
      m.total_turning += angle;
      m.max_curvature = std::max(m.max_curvature, angle / (0.5 * (len + prev_len)));
    }
    prev = d;
    prev_len = len;
  }
  return m;
}

}  // namespace ghpf
