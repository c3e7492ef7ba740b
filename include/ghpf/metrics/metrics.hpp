// SPDX-License-Identifier: Apache-2.0
// Path-in, numbers-out evaluation shared by every planner, on maps and in volumes.
#pragma once

#include <span>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"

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

/// Scores a polyline in world metres against P (cell-wise constant, so the risk integral is
/// exact: each segment is split where it crosses a cell boundary). Turning is the angle between
/// consecutive non-degenerate segments. Points outside the grid count as P = 0.
template <int D>
PathMetrics evaluate_path(const Fitness<D>& p, std::span<const std::type_identity_t<Vec<D>>> path);

/// One piece of a straight segment inside one cell: `mid` is the piece's midpoint (grid
/// coordinates, it names the cell) and `fraction` its share of the segment's length.
template <int D>
struct SegmentPiece {
  Vec<D> mid;
  double fraction = 0.0;
};

/// The segment a -> b (grid coordinates) cut where it crosses a cell boundary, in order; pieces
/// of zero length (a crossing exactly through a corner) are dropped. With P constant per cell,
/// the sum of fraction x length / P over the pieces is the exact risk integral of eq. (5):
/// evaluate_path and the least-risk reference (baselines/least_risk.hpp) both score by it.
template <int D>
std::vector<SegmentPiece<D>> segment_pieces(const Vec<D>& a, const Vec<D>& b);

}  // namespace ghpf
