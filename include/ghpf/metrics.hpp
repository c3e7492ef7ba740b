// SPDX-License-Identifier: Apache-2.0
// Path-in, numbers-out evaluation shared by every planner.
#pragma once

#include <span>
#include <vector>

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

/// One piece of a straight segment inside one cell: `mid` is the piece's midpoint (grid
/// coordinates, it names the cell) and `fraction` its share of the segment's length.
struct SegmentPiece {
  Vec2 mid;
  double fraction = 0.0;
};

/// The segment a -> b (grid coordinates) cut where it crosses a cell boundary, in order; pieces
/// of zero length (a crossing exactly through a corner) are dropped. With P constant per cell,
/// the sum of fraction x length / P over the pieces is the exact risk integral of eq. (5):
/// evaluate_path and the least-risk reference (baselines/least_risk.hpp) both score by it.
std::vector<SegmentPiece> segment_pieces(Vec2 a, Vec2 b);

/// Scores a polyline in world metres against the map P (cell-wise constant, so the risk
/// integral is exact: each segment is split at cell boundaries). Points outside the map count as
/// P = 0.
PathMetrics evaluate_path(const FitnessMap& p, std::span<const Vec2> path);

}  // namespace ghpf
