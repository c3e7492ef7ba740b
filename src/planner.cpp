// SPDX-License-Identifier: Apache-2.0
#include "ghpf/planner.hpp"

#include <chrono>
#include <sstream>

#include "ghpf/error.hpp"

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

PlanResult plan(const FitnessMap& p, Vec2 start, Vec2 goal, const PlanOptions& options,
                const SolveControl& control) {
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
