// SPDX-License-Identifier: Apache-2.0
// ghpf.Planner: the planner session (plan/planner_session.hpp) on a map. Plans run with the GIL
// released; Ctrl-C stops them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "maps.hpp"
#include "plan_options.hpp"
#include "session_cells.hpp"
#include "solve_guard.hpp"

namespace ghpf::python {
namespace {

using Pair = std::pair<double, double>;
using IntPair = std::pair<int, int>;

Planner make_planner(const py::handle& p, std::optional<double> resolution,
                     std::optional<Pair> origin, const std::string& setting, double gamma,
                     double floor, const std::string& solver, double tol, double abs_tol,
                     int max_iter, double step_cells, double min_step_cells, double stall_cells,
                     double goal_radius_cells, const std::string& objective, double epsilon) {
  const FitnessArg map(p, resolution, origin);
  const PlanOptions options =
      plan_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, step_cells,
                   min_step_cells, stall_cells, goal_radius_cells, objective, epsilon);
  return Planner(map.map(), options);
}

}  // namespace

void bind_planner(py::module_& m) {
  const PotentialOptions pd;
  const TraceOptions td;
  py::class_<SessionReport>(m, "SessionReport", "What the last Planner.plan() reused and cost.")
      .def_property_readonly(
          "reuse", [](const SessionReport& r) { return std::string(session_reuse_name(r.reuse)); },
          "'nothing' (a cold solve), 'warm_start' (a solve from the last V), 'field' (the last "
          "field, a new trace only) or 'result' (nothing changed)")
      .def_readonly("changed_cells", &SessionReport::changed_cells)
      .def_readonly("iterations", &SessionReport::iterations)
      .def_readonly("setup_seconds", &SessionReport::setup_seconds)
      .def_readonly("solve_seconds", &SessionReport::solve_seconds)
      .def_readonly("trace_seconds", &SessionReport::trace_seconds)
      .def("__repr__", [](const SessionReport& r) {
        return "<ghpf.SessionReport reuse " + std::string(session_reuse_name(r.reuse)) + ", " +
               std::to_string(r.iterations) + " iterations>";
      });
  py::class_<Planner>(m, "Planner",
                      R"(A planning session on one map: it keeps the map, the options and the
last field, so a replan pays only for what changed (docs/python.md, "Planner sessions").

Planner(p, *, resolution, origin, setting, gamma, floor, solver, tol, abs_tol, max_iter,
        step_cells, min_step_cells, stall_cells, goal_radius_cells, objective, epsilon)
takes the options of ghpf.plan; p is copied. set_start / set_goal ((x, y) metres),
update_cells(cells (N, 2) of (i, j), values (N,)) and update_box((i0, j0), (i1, j1), value)
change the problem; each checks first and changes nothing when it raises. plan() returns the
PlanResult, equal to a fresh ghpf.plan of the same problem (to the solver's tolerance after a
warm start). The result is the session's own, not a copy: the next plan() changes it.)")
      .def(py::init(&make_planner), py::arg("p"), py::kw_only(), py::arg("resolution") = py::none(),
           py::arg("origin") = py::none(),
           py::arg("setting") = std::string(hpf_setting_name(pd.setting)),
           py::arg("gamma") = pd.gamma, py::arg("floor") = pd.floor, py::arg("solver") = pd.solver,
           py::arg("tol") = pd.solver_params.rel_tol, py::arg("abs_tol") = pd.solver_params.abs_tol,
           py::arg("max_iter") = pd.solver_params.max_iterations,
           py::arg("step_cells") = td.step_cells, py::arg("min_step_cells") = td.min_step_cells,
           py::arg("stall_cells") = td.stall_cells,
           py::arg("goal_radius_cells") = td.goal_radius_cells,
           py::arg("objective") = std::string(objective_name(pd.objective)),
           py::arg("epsilon") = pd.epsilon_cells)
      .def(
          "set_start",
          [](Planner& s, const py::handle& start) { s.set_start(point_from(start, "start")); },
          py::arg("start"),
          "Start at (x, y) metres. InvalidProblemError outside the map or at P = 0; "
          "NoPathError when the current goal-rooted field shows it cut off from the goal.")
      .def(
          "set_goal",
          [](Planner& s, const py::handle& goal) { s.set_goal(point_from(goal, "goal")); },
          py::arg("goal"),
          "Goal at (x, y) metres. InvalidProblemError outside the map or at P = 0.")
      .def("update_cells", &update_session_cells<2>, py::arg("cells"), py::arg("values"),
           "Sets P at cells (an (N, 2) array of (i, j), row j from the south edge) to values "
           "(N,). InvalidProblemError for a cell outside, InvalidMapError for a P not in [0, 1].")
      .def(
          "update_box",
          [](Planner& s, IntPair lo, IntPair hi, double value) {
            s.update_box({lo.first, lo.second}, {hi.first, hi.second}, value);
          },
          py::arg("lo"), py::arg("hi"), py::arg("value"),
          "Sets P = value in the cells (i, j) with lo <= (i, j) <= hi.")
      .def(
          "plan",
          [](Planner& s, py::object progress) -> const PlanResult& {
            SolveGuard guard(std::move(progress));
            return *guarded(guard, [&](const SolveControl& control) { return &s.plan(control); });
          },
          py::arg("progress") = py::none(), py::return_value_policy::reference_internal,
          "Plans from the start to the goal, reusing what the changes left valid (see report).")
      .def_property_readonly(
          "report", [](const Planner& s) { return s.report(); },
          "The SessionReport of the last plan()")
      .def_property_readonly(
          "map",
          [](py::object self) {
            auto& s = self.cast<Planner&>();
            // Read-only: the session's map changes through update_cells / update_box only.
            return field_view(const_cast<FitnessMap&>(s.map()), self, false);
          },
          "The session's P, a read-only (ny, nx) view");
}

}  // namespace ghpf::python
