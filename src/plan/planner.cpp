// SPDX-License-Identifier: Apache-2.0
#include "ghpf/plan/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "ghpf/elapsed.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "path/descent.hpp"

namespace ghpf {

namespace {

using ghpf::detail::seconds_since;

template <int D>
void write_point(std::ostream& out, const Vec<D>& p) {
  out << "(";
  for (int axis = 0; axis < D; ++axis) out << (axis > 0 ? ", " : "") << p[axis];
  out << ")";
}

/// The k-th of n unit directions: evenly spaced on the circle, or on the sphere along a golden
/// spiral (equal areas per point).
template <int D>
Vec<D> fan_direction(int k, int n) {
  Vec<D> d{};
  if constexpr (D == 2) {
    const double a = 2.0 * std::numbers::pi * k / n;
    d.x = std::cos(a);
    d.y = std::sin(a);
  } else {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double a = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
    d.x = r * std::cos(a);
    d.y = r * std::sin(a);
    d.z = z;
  }
  return d;
}

}  // namespace

std::string_view plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::kReached:
      return "reached";
    case PlanStatus::kReachedWithFallback:
      return "reached_with_fallback";
    case PlanStatus::kStoppedShort:
      return "stopped_short";
  }
  return "unknown";
}

void check_trace_options(const TraceOptions& o) {
  const bool positive = o.step_cells > 0.0 && o.min_step_cells > 0.0 &&
                        o.min_step_cells <= o.step_cells && o.stall_cells > 0.0 &&
                        o.goal_radius_cells >= 0.0 && std::isfinite(o.step_cells) &&
                        std::isfinite(o.stall_cells) && std::isfinite(o.goal_radius_cells);
  if (!positive) {
    throw Error(ErrorCode::kUsage,
                "trace options: step, minimum step and stall length must be positive and finite "
                "(minimum step <= step), the goal radius finite and >= 0");
  }
  if (!(o.max_length_cells >= 0.0)) {
    throw Error(ErrorCode::kUsage, "trace options: the look-ahead length must be >= 0");
  }
  if (o.fan < 0 || o.fan > 1024) {
    throw Error(ErrorCode::kUsage, "trace options: the fan must be 0 to 1024 streamlines, got " +
                                       std::to_string(o.fan));
  }
}

template <int D>
BasicTracedPath<D> trace_fan(const Fitness<D>& p, const BasicPotential<D>& potential,
                             BasicPathTracer<D>& tracer, const Vec<D>& start, const Vec<D>& goal,
                             int fan, PathMetrics& metrics) {
  BasicTracedPath<D> best = tracer.trace(start, goal);
  metrics = evaluate_path(p, best.points);
  if (fan == 0) return best;
  const Geometry<D>& g = potential.v.geometry();
  const Index<D> from = *g.cell_at(start);
  for (int k = 0; k < fan; ++k) {
    Vec<D> q = start;
    const Vec<D> d = fan_direction<D>(k, fan);
    for (int axis = 0; axis < D; ++axis) q[axis] += g.resolution * d[axis];
    const std::optional<Index<D>> cell = g.cell_at(q);
    // Within one cell of the start, q's cell is the start's or a neighbour; the step is taken
    // only where the fallback could take it (every cell of its bounding box admissible).
    if (!cell || !is_admissible(potential.state[*cell])) continue;
    if (*cell != from && !detail::move_is_clear(potential, from, *cell)) continue;
    BasicTracedPath<D> candidate = tracer.trace(q, goal);
    if (!candidate.reached_goal()) continue;
    candidate.points.insert(candidate.points.begin(), start);
    const PathMetrics m = evaluate_path(p, candidate.points);
    if (m.risk < metrics.risk) {
      best = std::move(candidate);
      metrics = m;
    }
  }
  return best;
}

template <int D>
Index<D> locate(const Geometry<D>& geometry, const Vec<D>& point, const char* what) {
  const std::optional<Index<D>> c = geometry.cell_at(point);
  if (!c) {
    const Vec<D> lo = geometry.lower_corner();
    const Vec<D> hi = geometry.upper_corner();
    std::ostringstream msg;
    msg << what << " ";
    write_point(msg, point);
    msg << " m is outside the " << kGridWord<D> << " ";
    for (int axis = 0; axis < D; ++axis) {
      msg << (axis > 0 ? " x " : "") << "[" << lo[axis] << ", " << hi[axis] << "]";
    }
    msg << " m";
    throw Error(ErrorCode::kInvalidProblem, msg.str());
  }
  return *c;
}

template <int D>
Index<D> check_path_start(const BasicPotential<D>& potential, const Vec<D>& point,
                          std::string_view what) {
  const std::string name(what);
  const Index<D> c = locate(potential.v.geometry(), point, name.c_str());
  std::ostringstream where;
  where << name << " ";
  write_point(where, point);
  where << " m, " << kCellWord<D> << " " << index_text(c) << ",";
  switch (potential.state[c]) {
    case CellState::kForbidden:
      throw Error(ErrorCode::kInvalidProblem, where.str() + " is forbidden (P = 0)");
    case CellState::kExcluded:
      throw Error(ErrorCode::kNoPath, "no path: " + where.str() +
                                          " is not connected to the goal through " + kCellWord<D> +
                                          "s with P > 0");
    default:
      return c;
  }
}

template <int D>
BasicMultiPlanResult<D> plan_starts(const Fitness<D>& p,
                                    std::span<const std::type_identity_t<Vec<D>>> starts,
                                    const Vec<D>& goal, const PlanOptions& options,
                                    const SolveControl& control,
                                    std::span<const std::string> names) {
  if (options.potential.setting == HpfSetting::kNeumann &&
      options.potential.objective != Objective::kRisk) {
    throw Error(ErrorCode::kUsage,
                "the neumann setting's source is the start, so many starts need one solve each; "
                "choose a start-free setting (neumann-inflow, dirichlet, biharmonic)");
  }
  check_trace_options(options.trace);
  const auto t0 = std::chrono::steady_clock::now();
  if (!names.empty() && names.size() != starts.size()) {
    throw Error(ErrorCode::kUsage, "plan_starts: " + std::to_string(names.size()) + " names for " +
                                       std::to_string(starts.size()) + " starts");
  }
  auto name = [&](std::size_t k) {
    if (!names.empty()) return names[k];
    return starts.size() == 1 ? std::string("start") : "start " + std::to_string(k + 1);
  };
  // Every start outside the grid is refused before the solve.
  for (std::size_t k = 0; k < starts.size(); ++k) locate(p.geometry(), starts[k], name(k).c_str());
  const Index<D> goal_cell = locate(p.geometry(), goal, "goal");
  BasicMultiPlanResult<D> r;
  r.potential = solve_goal_potential(p, goal_cell, options.potential, control);
  r.times.solve = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    check_path_start(r.potential, starts[k], name(k));
  }
  const Policy<D> policy(r.potential);
  BasicPathTracer<D> tracer(r.potential, policy, options.trace);
  for (const Vec<D>& s : starts) {
    PathMetrics m;
    r.paths.push_back(trace_fan(p, r.potential, tracer, s, goal, options.trace.fan, m));
    r.metrics.push_back(m);
  }
  r.times.trace = seconds_since(t1);
  r.times.total = seconds_since(t0);
  return r;
}

template <int D>
BasicPlanResult<D> plan(const Fitness<D>& p, const Vec<D>& start, const Vec<D>& goal,
                        const PlanOptions& options, const SolveControl& control) {
  check_trace_options(options.trace);
  // The start-free fields (the settings other than neumann, and the risk objective) are solved
  // towards the goal and traced from the start.
  if (options.potential.setting != HpfSetting::kNeumann ||
      options.potential.objective == Objective::kRisk) {
    BasicMultiPlanResult<D> m =
        plan_starts(p, std::span<const Vec<D>>(&start, 1), goal, options, control);
    BasicPlanResult<D> r;
    r.potential = std::move(m.potential);
    r.path = std::move(m.paths.front());
    r.metrics = m.metrics.front();
    r.times = m.times;
    r.status = plan_status(r.path);
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Index<D> start_cell = locate(p.geometry(), start, "start");
  const Index<D> goal_cell = locate(p.geometry(), goal, "goal");
  BasicPlanResult<D> r;
  r.potential = solve_potential(p, start_cell, goal_cell, options.potential, control);
  r.times.solve = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const Policy<D> policy(r.potential);
  BasicPathTracer<D> tracer(r.potential, policy, options.trace);
  r.path = trace_fan(p, r.potential, tracer, start, goal, options.trace.fan, r.metrics);
  r.times.trace = seconds_since(t1);
  r.times.total = seconds_since(t0);
  r.status = plan_status(r.path);
  return r;
}

template BasicTracedPath<2> trace_fan<2>(const Fitness<2>&, const BasicPotential<2>&,
                                         BasicPathTracer<2>&, const Vec<2>&, const Vec<2>&, int,
                                         PathMetrics&);
template BasicTracedPath<3> trace_fan<3>(const Fitness<3>&, const BasicPotential<3>&,
                                         BasicPathTracer<3>&, const Vec<3>&, const Vec<3>&, int,
                                         PathMetrics&);
template Index<2> locate<2>(const Geometry<2>&, const Vec<2>&, const char*);
template Index<3> locate<3>(const Geometry<3>&, const Vec<3>&, const char*);
template Index<2> check_path_start<2>(const BasicPotential<2>&, const Vec<2>&, std::string_view);
template Index<3> check_path_start<3>(const BasicPotential<3>&, const Vec<3>&, std::string_view);
template BasicMultiPlanResult<2> plan_starts<2>(const Fitness<2>&, std::span<const Vec<2>>,
                                                const Vec<2>&, const PlanOptions&,
                                                const SolveControl&, std::span<const std::string>);
template BasicMultiPlanResult<3> plan_starts<3>(const Fitness<3>&, std::span<const Vec<3>>,
                                                const Vec<3>&, const PlanOptions&,
                                                const SolveControl&, std::span<const std::string>);
template BasicPlanResult<2> plan<2>(const Fitness<2>&, const Vec<2>&, const Vec<2>&,
                                    const PlanOptions&, const SolveControl&);
template BasicPlanResult<3> plan<3>(const Fitness<3>&, const Vec<3>&, const Vec<3>&,
                                    const PlanOptions&, const SolveControl&);

}  // namespace ghpf
