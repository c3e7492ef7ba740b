// SPDX-License-Identifier: Apache-2.0
// A* on the 8-connected cell graph (grid_graph.hpp): the least-risk cell path.
#pragma once

#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/grid/grid.hpp"

namespace ghpf::baselines {

/// The cheapest cell path from start to goal, edge cost = length x mean 1/P of the two cells,
/// no corner cutting. On a binary map (P in {0, 1}) the cost is the MovingAI octile optimum.
/// Heuristic: octile distance / max P (admissible and consistent). O(N log N) for N cells.
/// Throws Error(kInvalidProblem) for bad endpoints (check_problem), Error(kNoPath) if the goal
/// cannot be reached.
GridPath astar(const FitnessMap& p, CellIndex start, CellIndex goal);

}  // namespace ghpf::baselines
