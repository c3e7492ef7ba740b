// SPDX-License-Identifier: Apache-2.0
// solve / solve_volume and plan / plan_volume after their keywords, written once over the
// dimension: each bound function places P (BasicFitnessArg), checks its keywords
// (solve_options, plan_options) and hands over to these.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>

#include "arrays.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "solve_guard.hpp"

namespace ghpf::python {

/// The field of P for start and goal ((x, y) or (x, y, z) metres). Start-free (Fig. 7, and the
/// risk objective): no source, a start, if given, is only checked to lie on the grid; the
/// neumann setting needs a start.
template <int D>
BasicPotential<D> solve_grid(const Fitness<D>& p, const py::handle& start, const py::handle& goal,
                             const PotentialOptions& options, py::object progress) {
  const Geometry<D>& g = p.geometry();
  const Index<D> goal_cell = locate(g, point_from<D>(goal, "goal"), "goal");
  SolveGuard guard(std::move(progress));
  if (!needs_start(options.setting) || options.objective == Objective::kRisk) {
    if (!start.is_none()) locate(g, point_from<D>(start, "start"), "start");
    return guarded(guard, [&](const SolveControl& control) {
      return solve_goal_potential(p, goal_cell, options, control);
    });
  }
  if (start.is_none()) {
    throw Error(ErrorCode::kUsage, "start: the neumann setting needs a start (its source)");
  }
  const Index<D> start_cell = locate(g, point_from<D>(start, "start"), "start");
  return guarded(guard, [&](const SolveControl& control) {
    return solve_potential(p, start_cell, goal_cell, options, control);
  });
}

/// plan() from start to goal; as `ghpf plan`, a path that stops short is an internal error
/// (trace_path guarantees arrival from any admissible start).
template <int D>
BasicPlanResult<D> plan_grid(const Fitness<D>& p, const py::handle& start, const py::handle& goal,
                             const PlanOptions& options, py::object progress) {
  const Vec<D> from = point_from<D>(start, "start");
  const Vec<D> to = point_from<D>(goal, "goal");
  SolveGuard guard(std::move(progress));
  BasicPlanResult<D> r = guarded(
      guard, [&](const SolveControl& control) { return plan(p, from, to, options, control); });
  if (!r.path.reached_goal()) {
    throw Error(ErrorCode::kInternal, "the traced path stopped before the goal (" +
                                          std::to_string(r.path.points.size()) + " points)");
  }
  return r;
}

}  // namespace ghpf::python
