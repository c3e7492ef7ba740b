// SPDX-License-Identifier: Apache-2.0
#include "ghpf/planner.hpp"

#include <chrono>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/setting_potential.hpp"

namespace ghpf {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

CellIndex locate(const GridGeometry& geometry, Vec2 point, const char* what) {
  const std::optional<CellIndex> c = geometry.cell_at(point);
  if (!c) {
    const Vec2 lo = geometry.lower_left();
    const Vec2 hi = geometry.upper_right();
    std::ostringstream msg;
    msg << what << " (" << point.x << ", " << point.y << ") m is outside the map [" << lo.x << ", "
        << hi.x << "] x [" << lo.y << ", " << hi.y << "] m";
    throw Error(ErrorCode::kInvalidProblem, msg.str());
  }
  return *c;
}

CellIndex check_path_start(const Potential& potential, Vec2 point, std::string_view what) {
  const std::string name(what);
  const CellIndex c = locate(potential.v.geometry(), point, name.c_str());
  std::ostringstream where;
  where << name << " (" << point.x << ", " << point.y << ") m, cell (" << c.i << ", " << c.j
        << "),";
  switch (potential.state[c]) {
    case CellState::kForbidden:
      throw Error(ErrorCode::kInvalidProblem, where.str() + " is forbidden (P = 0)");
    case CellState::kExcluded:
      throw Error(ErrorCode::kNoPath, "no path: " + where.str() +
                                          " is not connected to the goal through cells with P > 0");
    default:
      return c;
  }
}

MultiPlanResult plan_starts(const FitnessMap& p, std::span<const Vec2> starts, Vec2 goal,
                            const PlanOptions& options, const SolveControl& control) {
  if (options.potential.setting == HpfSetting::kNeumann &&
      options.potential.objective != Objective::kRisk) {
    throw Error(ErrorCode::kUsage,
                "the neumann setting's source is the start, so many starts need one solve each; "
                "choose a start-free setting (neumann-inflow, dirichlet, biharmonic)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto name = [&](std::size_t k) {
    return starts.size() == 1 ? std::string("start") : "start " + std::to_string(k + 1);
  };
  // Every start outside the map is refused before the solve.
  for (std::size_t k = 0; k < starts.size(); ++k) locate(p.geometry(), starts[k], name(k).c_str());
  const CellIndex goal_cell = locate(p.geometry(), goal, "goal");
  MultiPlanResult r;
  r.potential = solve_goal_potential(p, goal_cell, options.potential, control);
  r.times.solve = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    check_path_start(r.potential, starts[k], name(k));
  }
  const PolicyField policy(r.potential);
  PathTracer tracer(r.potential, policy, options.trace);
  for (const Vec2& s : starts) {
    r.paths.push_back(tracer.trace(s, goal));
    r.metrics.push_back(evaluate_path(p, r.paths.back().points));
  }
  r.times.trace = seconds_since(t1);
  r.times.total = seconds_since(t0);
  return r;
}

PlanResult plan(const FitnessMap& p, Vec2 start, Vec2 goal, const PlanOptions& options,
                const SolveControl& control) {
  // The start-free fields (the settings other than neumann, and the risk objective) are solved
  // towards the goal and traced from the start.
  if (options.potential.setting != HpfSetting::kNeumann ||
      options.potential.objective == Objective::kRisk) {
    MultiPlanResult m = plan_starts(p, std::span<const Vec2>(&start, 1), goal, options, control);
    PlanResult r;
    r.potential = std::move(m.potential);
    r.path = std::move(m.paths.front());
    r.metrics = m.metrics.front();
    r.times = m.times;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const CellIndex start_cell = locate(p.geometry(), start, "start");
  const CellIndex goal_cell = locate(p.geometry(), goal, "goal");
  PlanResult r;
  r.potential = solve_potential(p, start_cell, goal_cell, options.potential, control);
  r.times.solve = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const PolicyField policy(r.potential);
  r.path = trace_path(r.potential, policy, start, goal, options.trace);
  r.times.trace = seconds_since(t1);
  r.metrics = evaluate_path(p, r.path.points);
  r.times.total = seconds_since(t0);
  return r;
}

}  // namespace ghpf
