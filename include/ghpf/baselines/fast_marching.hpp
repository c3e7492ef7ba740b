// SPDX-License-Identifier: Apache-2.0
// Fast marching for the eikonal equation |grad T| = 1/P and the geodesic it defines: the least
// risk of eq. (5) from every cell to the goal, and the path that attains it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::baselines {

struct FastMarchingOptions {
  int order = 2;  ///< 1: first-order upwind; 2: second order where two upwind values exist
  /// The goal cell, its 8 neighbours and every cell whose centre lies within this distance
  /// (metres) of the goal point start with the risk of the straight segment from the goal point
  /// (the exact T where P is uniform around the goal): the point source is singular, and without
  /// a disc of fixed radius even the second-order scheme converges at first order.
  double exact_radius = 0.0;
  /// Stop once this cell is accepted (its T is final; cells with larger T stay unknown).
  std::optional<CellIndex> stop_at;
};

/// T per cell centre (metres of risk; infinite where not reached or forbidden).
struct TravelTimes {
  Field<double> t;
  std::vector<std::uint8_t> known;   ///< 1 where t is final
  std::vector<std::uint8_t> seeded;  ///< 1 where t is the straight segment's risk
  CellIndex goal{};
  Vec2 goal_point{};
  double exact_radius = 0.0;
  std::size_t accepted = 0;
};

/// Solves |grad T| = 1/P (T = risk to the goal, the value function of eq. 5) by Sethian's fast
/// marching from the goal point, with P cell-wise constant and P = 0 cells excluded. Cells are
/// 4-connected through faces, as the GHPF operator. O(N log N). Throws Error(kInvalidMap) for P
/// outside [0, 1], Error(kInvalidProblem) if the goal is outside the map or forbidden.
TravelTimes fast_marching(const FitnessMap& p, Vec2 goal, const FastMarchingOptions& options = {});

/// A geodesic traced from `start` down T to the goal point, world metres. Gradient descent on the
/// bilinearly interpolated upwind gradient of T in quarter-cell steps; a step that would cross a
/// forbidden cell, or a stall, gives way to steps through cell centres to the lowest neighbouring
/// T, which strictly decreases, so the trace always ends at the goal. Every segment crosses
/// only cells with P > 0. Throws Error(kNoPath) if T is infinite at the start.
std::vector<Vec2> geodesic(const FitnessMap& p, const TravelTimes& times, Vec2 start);

/// The whole plan: check the problem (check_problem), march from the goal until the start is
/// accepted, trace the geodesic. Error(kNoPath) when start and goal are not connected.
struct FastMarchingPath {
  std::vector<Vec2> points;
  double travel_time = 0.0;  ///< T at the start cell centre (metres of risk)
  std::size_t accepted = 0;
};
FastMarchingPath fast_marching_path(const FitnessMap& p, Vec2 start, Vec2 goal, int order = 2);

}  // namespace ghpf::baselines
