// SPDX-License-Identifier: Apache-2.0
// Result types, on maps and volumes (the members they share bound once over the dimension).
// Their arrays are views over the C++ results (read-only, no copies) and keep the result object
// alive.
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::python {
namespace {

py::dict report_dict(const SolveReport& r) {
  py::dict d;
  d["solver"] = r.solver;
  d["iterations"] = r.iterations;
  d["initial_residual"] = r.initial_residual;
  d["final_residual"] = r.final_residual;
  d["relative_residual"] = r.relative_residual;
  d["converged"] = r.converged;
  d["setup_seconds"] = r.setup_seconds;
  d["solve_seconds"] = r.solve_seconds;
  return d;
}

void bind_report(py::module_& m) {
  py::class_<SolveReport>(m, "SolveReport",
                          "What the linear solve did; residuals are Euclidean norms over the "
                          "unknowns of eq. (10)'s discrete system.")
      .def_readonly("solver", &SolveReport::solver, "'mg' or 'cg'")
      .def_readonly("iterations", &SolveReport::iterations)
      .def_readonly("initial_residual", &SolveReport::initial_residual)
      .def_readonly("final_residual", &SolveReport::final_residual)
      .def_readonly("relative_residual", &SolveReport::relative_residual, "final / ||b||")
      .def_readonly("converged", &SolveReport::converged)
      .def_readonly("setup_seconds", &SolveReport::setup_seconds, "seconds")
      .def_readonly("solve_seconds", &SolveReport::solve_seconds, "seconds")
      .def("as_dict", &report_dict)
      .def("__repr__", [](const SolveReport& r) {
        std::ostringstream o;
        o << "<ghpf.SolveReport " << r.solver << ", " << r.iterations << " iterations, relative "
          << "residual " << r.relative_residual << (r.converged ? "" : ", NOT converged") << ">";
        return o.str();
      });
}

/// What a field's and a plan result's shared members say, per dimension ("" for none).
struct ResultDocs {
  const char* potential;  ///< the class docstrings
  const char* plan_result;
  const char* v;
  const char* state;
  const char* start;
  const char* goal;
  const char* path;
  const char* report;
  const char* field;
};

template <int D>
py::tuple index_tuple(const Index<D>& c) {
  if constexpr (D == 2) {
    return py::make_tuple(c.i, c.j);
  } else {
    return py::make_tuple(c.i, c.j, c.k);
  }
}

/// Potential / VolumePotential with the members they share: v, state, start_cell / start_voxel,
/// goal_..., unknowns, forbidden_..., excluded_..., report. The caller adds the rest.
template <int D>
py::class_<BasicPotential<D>> bind_potential_members(py::module_& m, const char* name,
                                                     const ResultDocs& docs) {
  using P = BasicPotential<D>;
  const std::string cell = kCellWord<D>;
  py::class_<P> c(m, name, docs.potential);
  c.def_property_readonly(
       "v", [](py::object self) { return field_view(self.cast<P&>().v, self, false); }, docs.v)
      .def_property_readonly(
          "state", [](py::object self) { return field_view(self.cast<P&>().state, self, false); },
          docs.state)
      .def_property_readonly(("start_" + cell).c_str(),
                             [](const P& p) { return index_tuple(p.start); }, docs.start)
      .def_property_readonly(("goal_" + cell).c_str(),
                             [](const P& p) { return index_tuple(p.goal); }, docs.goal)
      .def_readonly("unknowns", &P::unknowns)
      .def_readonly(("forbidden_" + cell + "s").c_str(), &P::forbidden_cells)
      .def_readonly(("excluded_" + cell + "s").c_str(), &P::excluded_cells)
      .def_readonly("report", &P::report);
  return c;
}

/// PlanResult / VolumePlanResult with the members they share: path, metrics, report, potential.
template <int D>
py::class_<BasicPlanResult<D>> bind_plan_result_members(py::module_& m, const char* name,
                                                        const ResultDocs& docs) {
  using R = BasicPlanResult<D>;
  py::class_<R> c(m, name, docs.plan_result);
  c.def_property_readonly(
       "path", [](py::object self) { return points_view(self.cast<R&>().path.points, self); },
       docs.path)
      .def_readonly("metrics", &R::metrics)
      .def_property_readonly(
          "report", [](R& r) -> SolveReport& { return r.potential.report; },
          py::return_value_policy::reference_internal, docs.report)
      .def_property_readonly(
          "potential", [](R& r) -> BasicPotential<D>& { return r.potential; },
          py::return_value_policy::reference_internal, docs.field);
  return c;
}

const ResultDocs kMapDocs{
    "The solved field V of eq. (10) with the role of every cell. numpy.asarray(potential) is V.",
    "ghpf.plan's answer: the path, its scores, the field.",
    "V as a read-only (ny, nx) float64 array (no copy): 1 at the start, 0 at the goal, "
    "dimensionless; 1 in forbidden and excluded cells",
    "(ny, nx) uint8: 0 forbidden (P = 0), 1 excluded (not connected), 2 active, 3 start, 4 goal",
    "(i, j); (-1, -1) in the start-free settings",
    "(i, j)",
    "read-only (N, 2) float64 array of (x, y) world metres from start to goal (no copy)",
    "the linear solve's report",
    "the solved field"};

const ResultDocs kVolumeDocs{
    "The solved V of eq. (10) on a volume.",
    "plan_volume's answer.",
    "read-only (nz, ny, nx) float64 view of V (no copy)",
    "(nz, ny, nx) uint8: 0 forbidden, 1 excluded, 2 active, 3 start, 4 goal",
    "",
    "",
    "read-only (N, 3) float64 view, (x, y, z) world metres from start to goal",
    "",
    ""};

void bind_potential(py::module_& m) {
  bind_potential_members<2>(m, "Potential", kMapDocs)
      .def_property_readonly(
          "setting", [](const Potential& p) { return std::string(hpf_setting_name(p.setting)); },
          "the HPF setting V solves: 'neumann', 'neumann-inflow', 'dirichlet' or 'biharmonic'")
      .def_property_readonly(
          "resolution", [](const Potential& p) { return p.v.geometry().resolution; },
          "metres per cell side")
      .def_property_readonly(
          "origin",
          [](const Potential& p) {
            return py::make_tuple(p.v.geometry().origin.x, p.v.geometry().origin.y);
          },
          "(x, y) of the lower-left corner of cell (0, 0), metres")
      .def_property_readonly("shape",
                             [](const Potential& p) { return py::make_tuple(p.v.ny(), p.v.nx()); })
      .def(
          "__array__",
          [](py::object self, py::object dtype) {
            py::array v = field_view(self.cast<Potential&>().v, self, false);
            return dtype.is_none() ? v : py::array(v.attr("astype")(dtype));
          },
          py::arg("dtype") = py::none());
  bind_potential_members<3>(m, "VolumePotential", kVolumeDocs);
}

/// Trace (a map's path) / VolumeTrace (a volume's): the points and the step counts.
template <int D>
void bind_trace(py::module_& m, const char* name, const char* path_doc) {
  using T = BasicTracedPath<D>;
  py::class_<T>(m, name, "A path traced down u = -grad V (eq. 11).")
      .def_property_readonly(
          "path", [](py::object self) { return points_view(self.cast<T&>().points, self); },
          path_doc)
      .def_property_readonly("reached_goal", &T::reached_goal)
      .def_readonly("rk4_steps", &T::rk4_steps, "continuous steps on the policy")
      .def_readonly("slide_steps", &T::slide_steps,
                    "of those, steps along one axis past an obstacle corner")
      .def_readonly("fallback_steps", &T::fallback_steps,
                    "cell-to-cell steps of the descent fallback");
}

void bind_plan_result(py::module_& m) {
  bind_plan_result_members<2>(m, "PlanResult", kMapDocs)
      .def_property_readonly(
          "trace", [](PlanResult& r) -> TracedPath& { return r.path; },
          py::return_value_policy::reference_internal, "the path with its step counts")
      .def_property_readonly(
          "times",
          [](const PlanResult& r) {
            py::dict d;
            d["solve"] = r.times.solve;
            d["trace"] = r.times.trace;
            d["total"] = r.times.total;
            return d;
          },
          "seconds: assemble + solve, policy + trace, total")
      .def("__repr__", [](const PlanResult& r) {
        std::ostringstream o;
        o << "<ghpf.PlanResult path " << r.metrics.length << " m, risk " << r.metrics.risk << " m, "
          << r.path.points.size() << " points, " << r.potential.report.iterations << " iterations ("
          << r.potential.report.solver << ")>";
        return o.str();
      });
}

void bind_volume_plan_result(py::module_& m) {
  bind_plan_result_members<3>(m, "VolumePlanResult", kVolumeDocs)
      .def_property_readonly("reached_goal",
                             [](const VolumePlanResult& r) { return r.path.reached_goal(); })
      .def_property_readonly(
          "trace", [](VolumePlanResult& r) -> VolumePath& { return r.path; },
          py::return_value_policy::reference_internal, "the path with its step counts");
}

}  // namespace

void bind_results(py::module_& m) {
  bind_report(m);
  bind_potential(m);
  bind_trace<2>(m, "Trace",
                "read-only (N, 2) float64 array of (x, y) world metres, start first (no copy)");
  bind_trace<3>(m, "VolumeTrace",
                "read-only (N, 3) float64 array of (x, y, z) world metres, start first (no copy)");
  bind_plan_result(m);
  bind_volume_plan_result(m);
}

}  // namespace ghpf::python
