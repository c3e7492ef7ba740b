// SPDX-License-Identifier: Apache-2.0
// One call from a map, a start and a goal to the field, the path and its scores.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "ghpf/grid.hpp"
#include "ghpf/metrics.hpp"
#include "ghpf/path.hpp"
#include "ghpf/policy.hpp"
#include "ghpf/potential.hpp"

namespace ghpf {

struct PlanOptions {
  PotentialOptions potential{};
  TraceOptions trace{};
};

struct PlanTimes {
  double solve = 0.0;  ///< assemble + solve, seconds
  double trace = 0.0;  ///< policy + path, seconds
  double total = 0.0;
};

struct PlanResult {
  Potential potential;
  TracedPath path;
  PathMetrics metrics;
  PlanTimes times;
};

/// The cell of a world point, or Error(kInvalidProblem) naming `what` ("start", "goal") if the
/// point lies outside the map.
CellIndex locate(const GridGeometry& geometry, Vec2 point, const char* what);

/// Plans from world points (metres): solve eq. (10), trace eq. (11), score (eq. 5). With a
/// start-free options.potential.setting, or objective kRisk, solves that field towards the goal
/// instead (solve_goal_potential) and traces from the start the same way.
PlanResult plan(const FitnessMap& p, Vec2 start, Vec2 goal, const PlanOptions& options = {},
                const SolveControl& control = {});

/// The cell of a path start in a solved field, or an error naming `what` ("start 3"):
/// kInvalidProblem outside the map or in a forbidden cell, kNoPath in a cell not connected to
/// the goal (kExcluded).
CellIndex check_path_start(const Potential& potential, Vec2 point, std::string_view what);

/// Many starts from one solve.
struct MultiPlanResult {
  Potential potential;
  std::vector<TracedPath> paths;     ///< one per start, in the order given
  std::vector<PathMetrics> metrics;  ///< of each path (eq. 5), against the P given
  PlanTimes times;                   ///< trace: all paths together
};

/// Solves a start-free field (options.potential.setting other than kNeumann, or objective kRisk)
/// once and traces one path per start (world metres; none is fine: the field and policy only).
/// Starts are checked with check_path_start, named "start K" (K from 1; "start" when there is
/// one). kNeumann with objective kHarmonic is Error(kUsage): its source is the start, so it
/// needs one solve per start (call plan() for each).
MultiPlanResult plan_starts(const FitnessMap& p, std::span<const Vec2> starts, Vec2 goal,
                            const PlanOptions& options = {}, const SolveControl& control = {});

}  // namespace ghpf
