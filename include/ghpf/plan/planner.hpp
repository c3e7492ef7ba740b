// SPDX-License-Identifier: Apache-2.0
// The front door: from a map or a volume, a start and a goal to the field, the path and its
// scores, in one call (OMPL's SimpleSetup for GHPF), templated on the dimension.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"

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

/// How a plan ended. A solve that does not converge is not a status but Error(kNotConverged):
/// an unconverged field carries none of the guarantees.
enum class PlanStatus {
  kReached,              ///< the path follows the policy from the start to the goal
  kReachedWithFallback,  ///< reached, with some cell-to-cell steps of the descent fallback
  kStoppedShort,         ///< stopped at TraceOptions::max_length_cells (a look-ahead)
};
std::string_view plan_status_name(PlanStatus status);

/// The status of a traced path.
template <int D>
PlanStatus plan_status(const BasicTracedPath<D>& path) {
  if (!path.reached_goal()) return PlanStatus::kStoppedShort;
  return path.used_fallback() ? PlanStatus::kReachedWithFallback : PlanStatus::kReached;
}

template <int D>
struct BasicPlanResult {
  BasicPotential<D> potential;
  BasicTracedPath<D> path;
  PathMetrics metrics;
  PlanTimes times;
  PlanStatus status = PlanStatus::kReached;
};
using PlanResult = BasicPlanResult<2>;
using VolumePlanResult = BasicPlanResult<3>;

/// The cell of a world point, or Error(kInvalidProblem) naming `what` ("start", "goal") if the
/// point lies outside the grid.
template <int D>
Index<D> locate(const Geometry<D>& geometry, const Vec<D>& point, const char* what);

/// The path of a plan on a solved field: the streamline from `start`, or with `fan` > 0
/// (TraceOptions::fan) the least risk (eq. 5, against `p`) of it and the streamlines from `fan`
/// points a cell around the start, each joined to it by one straight move that the descent
/// fallback could take (every cell of its bounding box admissible); candidates whose point is
/// not admissible are skipped. `metrics` receives the kept path's scores.
template <int D>
BasicTracedPath<D> trace_fan(const Fitness<D>& p, const BasicPotential<D>& potential,
                             BasicPathTracer<D>& tracer, const Vec<D>& start, const Vec<D>& goal,
                             int fan, PathMetrics& metrics);

/// Error(kUsage) for trace options no trace can follow (a step that is not positive, a negative
/// look-ahead); every plan checks them before it solves.
void check_trace_options(const TraceOptions& options);

/// Plans from world points (metres): solve eq. (10), trace eq. (11), score (eq. 5). With a
/// start-free options.potential.setting, or objective kRisk, solves that field towards the goal
/// instead (solve_goal_potential) and traces from the start the same way. Every option applies in
/// 2D and 3D alike, except the biharmonic setting, which a volume refuses (Error(kUsage)).
template <int D>
BasicPlanResult<D> plan(const Fitness<D>& p, const Vec<D>& start, const Vec<D>& goal,
                        const PlanOptions& options = {}, const SolveControl& control = {});

/// The cell of a path start in a solved field, or an error naming `what` ("start 3"):
/// kInvalidProblem outside the grid or in a forbidden cell, kNoPath in a cell not connected to
/// the goal (kExcluded).
template <int D>
Index<D> check_path_start(const BasicPotential<D>& potential, const Vec<D>& point,
                          std::string_view what);

/// Many starts from one solve.
template <int D>
struct BasicMultiPlanResult {
  BasicPotential<D> potential;
  std::vector<BasicTracedPath<D>> paths;  ///< one per start, in the order given
  std::vector<PathMetrics> metrics;       ///< of each path (eq. 5), against the P given
  PlanTimes times;                        ///< trace: all paths together
};
using MultiPlanResult = BasicMultiPlanResult<2>;
using VolumeMultiPlanResult = BasicMultiPlanResult<3>;

/// Solves a start-free field (options.potential.setting other than kNeumann, or objective kRisk)
/// once and traces one path per start (world metres; none is fine: the field and policy only).
/// Starts are checked with check_path_start, named "start K" (K from 1; "start" when there is
/// one), or by `names` when given (one per start: a file and line, say). kNeumann with objective
/// kHarmonic is Error(kUsage): its source is the start, so it needs one solve per start (call
/// plan() for each).
template <int D>
BasicMultiPlanResult<D> plan_starts(const Fitness<D>& p,
                                    std::span<const std::type_identity_t<Vec<D>>> starts,
                                    const Vec<D>& goal, const PlanOptions& options = {},
                                    const SolveControl& control = {},
                                    std::span<const std::string> names = {});

}  // namespace ghpf
