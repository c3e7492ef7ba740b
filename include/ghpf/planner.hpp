// SPDX-License-Identifier: Apache-2.0
// One call from a map, a start and a goal to the field, the path and its scores.
#pragma once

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

/// Plans from world points (metres): solve eq. (10), trace eq. (11), score (eq. 5).
PlanResult plan(const FitnessMap& p, Vec2 start, Vec2 goal, const PlanOptions& options = {},
                const SolveControl& control = {});

}  // namespace ghpf
