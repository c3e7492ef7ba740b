// SPDX-License-Identifier: Apache-2.0
// Path-in, numbers-out evaluation shared by every planner.
#pragma once

#include <span>

#include "ghpf/grid.hpp"

namespace ghpf {

struct PathMetrics {
  double length = 0.0;         ///< metres
  double risk = 0.0;           ///< integral of 1/P ds over the path (eq. 5), metres; inf if it
                               ///< crosses a P = 0 cell
  double min_fitness = 1.0;    ///< smallest P of any cell the path crosses
  double total_turning = 0.0;  ///< sum of |heading change| at the vertices, radians
  double max_curvature = 0.0;  ///< largest turning angle / mean adjacent segment length, 1/m
  std::size_t points = 0;
};

/// Scores a polyline in world metres against the map P (cell-wise constant, so the risk
/// integral is exact: each segment is split at cell boundaries). Points outside the map count as
/// P = 0.
PathMetrics evaluate_path(const FitnessMap& p, std::span<const Vec2> path);

}  // namespace ghpf
