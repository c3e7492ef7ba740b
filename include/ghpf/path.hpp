// SPDX-License-Identifier: Apache-2.0
// Tracing the path dx/ds = u / |u| (eq. 7, 11) from a start to the target.
#pragma once

#include <cstdint>
#include <vector>

#include "ghpf/grid.hpp"
#include "ghpf/policy.hpp"
#include "ghpf/potential.hpp"

namespace ghpf {

struct TraceOptions {
  double step_cells = 0.25;          ///< RK4 arc-length step, in cells
  double min_step_cells = 1.0 / 64;  ///< a step is halved down to this before falling back
  double stall_cells = 6.0;          ///< arc length (cells) without reaching a lower-V cell = stall
  double goal_radius_cells = 1.0;    ///< stop when this close to the goal point
  /// Stop after this much arc length (cells), short of the goal (reached_goal false); 0 = trace
  /// to the goal. A look-ahead for agents that follow the policy step by step (simulate.hpp).
  double max_length_cells = 0.0;
};

/// A traced path in world metres, first point the start, last point the goal.
struct TracedPath {
  std::vector<Vec2> points;
  bool reached_goal = false;
  int rk4_steps = 0;       ///< continuous steps on the interpolated policy
  int slide_steps = 0;     ///< of those, steps along one axis past an obstacle corner
  int fallback_steps = 0;  ///< cell-to-cell steps of the descent fallback
};

/// Follows the policy from `start` (world metres) to `goal`. Guarantees, for every start in an
/// admissible cell: the path never enters a cell that is not admissible, and it reaches the goal.
/// Where the continuous trace stalls (saddles, flat V in dead ends, obstacle corners) it falls
/// back to a descent tree on the cell graph (8-connected, no corner cutting), built once on
/// demand by a minimax-V Dijkstra from the goal, which cannot stall. Throws Error
/// (kInvalidProblem) if start is not in an admissible cell.
TracedPath trace_path(const Potential& potential, const PolicyField& policy, Vec2 start, Vec2 goal,
                      const TraceOptions& options = {});

/// Traces many paths on one field (many starts, one solve), building the descent tree at most
/// once. Keeps references to `potential` and `policy`, which must outlive it.
class PathTracer {
 public:
  PathTracer(const Potential& potential, const PolicyField& policy, TraceOptions options = {});
  TracedPath trace(Vec2 start, Vec2 goal);

 private:
  const Potential& potential_;
  const PolicyField& policy_;
  TraceOptions options_;
  std::vector<std::int64_t> descent_tree_;
};

}  // namespace ghpf
