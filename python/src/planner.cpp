// SPDX-License-Identifier: Apache-2.0
// ghpf.Planner: the planner session (plan/planner_session.hpp) on a map (session.hpp binds it,
// and ghpf.VolumePlanner, once over the dimension), and its SessionReport.
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "session.hpp"

namespace ghpf::python {

void bind_planner(py::module_& m) {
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
  bind_session<2>(
      m, {"Planner",
          R"(A planning session on one map: it keeps the map, the options and the
last field, so a replan pays only for what changed (docs/python.md, "Planner sessions").

Planner(p, *, resolution, origin, setting, gamma, floor, solver, tol, abs_tol, max_iter,
        step_cells, min_step_cells, stall_cells, goal_radius_cells, objective, epsilon)
takes the options of ghpf.plan; p is copied. set_start / set_goal ((x, y) metres),
update_cells(cells (N, 2) of (i, j), values (N,)) and update_box((i0, j0), (i1, j1), value)
change the problem; each checks first and changes nothing when it raises. plan() returns the
PlanResult, equal to a fresh ghpf.plan of the same problem (to the solver's tolerance after a
warm start). The result is the session's own, not a copy: the next plan() changes it.)",
          "Start at (x, y) metres. InvalidProblemError outside the map or at P = 0; "
          "NoPathError when the current goal-rooted field shows it cut off from the goal.",
          "Goal at (x, y) metres. InvalidProblemError outside the map or at P = 0.",
          "Sets P at cells (an (N, 2) array of (i, j), row j from the south edge) to values "
          "(N,). InvalidProblemError for a cell outside, InvalidMapError for a P not in [0, 1].",
          "Sets P = value in the cells (i, j) with lo <= (i, j) <= hi.",
          "Plans from the start to the goal, reusing what the changes left valid (see report).",
          "The session's P, a read-only (ny, nx) view"});
}

}  // namespace ghpf::python
