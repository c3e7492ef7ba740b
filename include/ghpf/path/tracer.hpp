// SPDX-License-Identifier: Apache-2.0
// Tracing the path dx/ds = u / |u| (eq. 7, 11) from a start to the target, on a map or through a
// volume, with one tracer and one fallback for both.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf {

namespace detail {
template <int D>
class DescentTree;
}  // namespace detail

struct TraceOptions {
  double step_cells = 0.25;          ///< RK4 arc-length step, in cells
  double min_step_cells = 1.0 / 64;  ///< a step is halved down to this before falling back
  double stall_cells = 6.0;          ///< arc length (cells) without reaching a lower-V cell = stall
  double goal_radius_cells = 1.0;    ///< stop when this close to the goal point
  /// Stop after this much arc length (cells), short of the goal (TraceStatus::kLookAhead); 0 =
  /// trace to the goal. A look-ahead for agents that follow the policy step by step
  /// (simulate.hpp).
  double max_length_cells = 0.0;
  /// Best of the fan (plan() and plan_starts()): besides the streamline from the start, trace
  /// from `fan` points one cell around it (evenly spaced on the circle, or spread over the
  /// sphere in a volume) and keep the path of least risk (eq. 5), the start joined to the point
  /// by a straight step. Every streamline reaches the goal (Prop. 3), so each candidate keeps
  /// the guarantees; 0 = the start's streamline alone, as the paper traces it. At most 1024.
  int fan = 0;
};

/// How a trace ended.
enum class TraceStatus {
  kReachedGoal,  ///< the path ends at the goal point (by the policy, the fallback, or both)
  kLookAhead,    ///< stopped after TraceOptions::max_length_cells, short of the goal
};

/// A traced path in world metres, first point the start; the last point is the goal when it was
/// reached.
template <int D>
struct BasicTracedPath {
  std::vector<Vec<D>> points;
  TraceStatus status = TraceStatus::kLookAhead;
  int rk4_steps = 0;       ///< continuous steps on the interpolated policy
  int slide_steps = 0;     ///< of those, steps along one axis past an obstacle edge or corner
  int fallback_steps = 0;  ///< cell-to-cell steps of the descent fallback

  bool reached_goal() const { return status == TraceStatus::kReachedGoal; }
  bool used_fallback() const { return fallback_steps > 0; }
};
using TracedPath = BasicTracedPath<2>;
using VolumePath = BasicTracedPath<3>;

/// Traces many paths on one field (many starts, one solve). Keeps references to `potential`
/// and `policy`, which must outlive it.
///
/// Guarantees, for every start in an admissible cell: the path never enters a cell that is not
/// admissible (each step is checked by an exact cell walk of its segment, and a segment through
/// a corner or an edge needs every cell around it), and it reaches the goal. Where the RK4
/// trace stalls (saddles, flat V in dead ends, obstacle corners) it falls back to a descent
/// tree on the cell graph (8- / 26-connected, a move only where every cell of its bounding box
/// is admissible, so no corner is cut), built once on the first stall by a Dijkstra from the
/// goal ordered by the highest V on the way and then by length: it follows the tree to a cell
/// below every V seen so far, so the trace cannot stall, and the tree reaches the goal from
/// every admissible cell. Throws Error(kInvalidProblem) if a start is not in an admissible cell.
template <int D>
class BasicPathTracer {
 public:
  BasicPathTracer(const BasicPotential<D>& potential, const Policy<D>& policy,
                  TraceOptions options = {});
  BasicPathTracer(const BasicPathTracer& other);
  BasicPathTracer(BasicPathTracer&& other) noexcept;
  ~BasicPathTracer();
  BasicTracedPath<D> trace(const Vec<D>& start, const Vec<D>& goal);

 private:
  const BasicPotential<D>& potential_;
  const Policy<D>& policy_;
  TraceOptions options_;
  // Started on the first stall and grown as far as the stalls need, kept for later traces.
  std::unique_ptr<detail::DescentTree<D>> descent_tree_;
};
using PathTracer = BasicPathTracer<2>;
using VolumePathTracer = BasicPathTracer<3>;

namespace detail {

/// Where a trace stands between two legs: what one MPI rank hands the next when the trace
/// crosses into its band (src/distributed/band_trace.cpp, docs/distributed.md "The path"). Not
/// used by BasicPathTracer.
template <int D>
struct TraceLeg {
  enum class Mode : int { kStream, kDescend, kDescendToGoal };
  Vec<D> pos{};  ///< grid coordinates of the leg's potential
  Mode mode = Mode::kStream;
  bool left_source = false;   ///< the exit from the start cell is done
  double best = 1.0;          ///< lowest V reached so far
  double since_progress = 0;  ///< arc (cells) since `best` last fell
  double arc = 0.0;           ///< arc length traced so far, cells
  long rk4_steps = 0;
  long slide_steps = 0;
  long fallback_steps = 0;
};

enum class LegEnd { kLeftRows, kReachedGoal, kLookAhead };

/// Continues `leg` on `potential` (a band of rows with a halo of at least 2, or a whole grid)
/// while its point lies in the rows [row_first, row_end) of the last axis, appending the points
/// (world metres) to `points`. The streamline and its stall rule are BasicPathTracer's; its
/// fallback is a local descent instead of the descent tree: cell to the admissible neighbour of
/// lowest V (8- / 26-connected, every cell of the move's bounding box admissible; on a tie the
/// first in z, y, x order from -1 to +1), until V is below every V seen (or the goal).
/// `max_rk4_steps`: past it, the descent is followed to the goal. Error(kInternal) if the
/// descent finds no lower neighbour (a local minimum of V: none in an exact solve, by the
/// discrete maximum principle).
template <int D>
LegEnd trace_leg(const BasicPotential<D>& potential, const Policy<D>& policy,
                 const TraceOptions& options, int row_first, int row_end, long max_rk4_steps,
                 const Vec<D>& goal_world, TraceLeg<D>& leg, std::vector<Vec<D>>& points);

}  // namespace detail

/// One trace from `start` to `goal` (world metres): BasicPathTracer's guarantees.
template <int D>
BasicTracedPath<D> trace_path(const BasicPotential<D>& potential, const Policy<D>& policy,
                              const Vec<D>& start, const Vec<D>& goal,
                              const TraceOptions& options = {});

}  // namespace ghpf
