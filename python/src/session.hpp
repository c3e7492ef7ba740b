// SPDX-License-Identifier: Apache-2.0
// ghpf.Planner and ghpf.VolumePlanner: the planner session (plan/planner_session.hpp) bound once
// over the dimension. Plans run with the GIL released; Ctrl-C stops them.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "maps.hpp"
#include "plan_options.hpp"
#include "solve_guard.hpp"

namespace ghpf::python {

/// update_cells: an (N, D) integer array of cells and N values, checked here for shape and by
/// the session for sense.
template <int D>
void update_session_cells(BasicPlanner<D>& session, const py::handle& cells,
                          const py::handle& values) {
  const auto c = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(cells);
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!c || c.ndim() != 2 || c.shape(1) != D) {
    throw Error(ErrorCode::kUsage, std::string("update_cells: cells must be an (N, ") +
                                       (D == 2 ? "2) array of (i, j)" : "3) array of (i, j, k)"));
  }
  if (!v || v.ndim() != 1) {
    throw Error(ErrorCode::kUsage, "update_cells: values must be a 1-D array of P");
  }
  // Beyond int, a cell is outside every grid: clamped to one the session refuses by name.
  auto narrow = [](long long x) {
    return static_cast<int>(std::clamp<long long>(x, -1, std::numeric_limits<int>::max()));
  };
  std::vector<Index<D>> at(static_cast<std::size_t>(c.shape(0)));
  for (std::size_t k = 0; k < at.size(); ++k) {
    for (int axis = 0; axis < D; ++axis) {
      at[k][axis] = narrow(c.at(static_cast<py::ssize_t>(k), axis));
    }
  }
  session.update_cells(at, std::vector<double>(v.data(), v.data() + v.size()));
}

/// The session constructor: P (as solve takes it) and the keywords of plan.
template <int D>
BasicPlanner<D> make_session(const py::handle& p, std::optional<double> resolution,
                             std::optional<Coordinates<D>> origin, const std::string& setting,
                             double gamma, double floor, const std::string& solver, double tol,
                             double abs_tol, int max_iter, double step_cells, double min_step_cells,
                             double stall_cells, double goal_radius_cells,
                             const std::string& objective, double epsilon) {
  const BasicFitnessArg<D> grid(p, resolution, origin);
  const PlanOptions options =
      plan_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, step_cells,
                   min_step_cells, stall_cells, goal_radius_cells, objective, epsilon);
  return BasicPlanner<D>(grid.map(), options);
}

/// What the session class and its methods say, per dimension.
struct SessionDocs {
  const char* name;  ///< "Planner" / "VolumePlanner"
  const char* doc;
  const char* set_start;
  const char* set_goal;
  const char* update_cells;
  const char* update_box;
  const char* plan;
  const char* map;
};

template <int D>
void bind_session(py::module_& m, const SessionDocs& docs) {
  using Session = BasicPlanner<D>;
  const PotentialOptions pd;
  const TraceOptions td;
  py::class_<Session>(m, docs.name, docs.doc)
      .def(py::init(&make_session<D>), py::arg("p"), py::kw_only(),
           py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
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
          [](Session& s, const py::handle& start) { s.set_start(point_from<D>(start, "start")); },
          py::arg("start"), docs.set_start)
      .def(
          "set_goal",
          [](Session& s, const py::handle& goal) { s.set_goal(point_from<D>(goal, "goal")); },
          py::arg("goal"), docs.set_goal)
      .def("update_cells", &update_session_cells<D>, py::arg("cells"), py::arg("values"),
           docs.update_cells)
      .def(
          "update_box",
          [](Session& s, CellTuple<D> lo, CellTuple<D> hi, double value) {
            s.update_box(from_tuple<Index<D>>(lo), from_tuple<Index<D>>(hi), value);
          },
          py::arg("lo"), py::arg("hi"), py::arg("value"), docs.update_box)
      .def(
          "plan",
          [](Session& s, py::object progress) -> const BasicPlanResult<D>& {
            SolveGuard guard(std::move(progress));
            return *guarded(guard, [&](const SolveControl& control) { return &s.plan(control); });
          },
          py::arg("progress") = py::none(), py::return_value_policy::reference_internal, docs.plan)
      .def_property_readonly(
          "report", [](const Session& s) { return s.report(); },
          "The SessionReport of the last plan()")
      .def_property_readonly(
          "map",
          [](py::object self) {
            auto& s = self.cast<Session&>();
            // Read-only: the session's map changes through update_cells / update_box only.
            return field_view(const_cast<Fitness<D>&>(s.map()), self, false);
          },
          docs.map);
}

}  // namespace ghpf::python
