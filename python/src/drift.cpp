// SPDX-License-Identifier: Apache-2.0
// The drift-sensitive GHPF (section IV, eq. 13-17): drift generators and plan_drift, on a map
// or, for a 3D P, in a volume.
#include <pybind11/stl.h>

#include <sstream>

#include "arrays.hpp"
#include "bindings.hpp"
#include "drift_array.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/drift_planner.hpp"
#include "grid_dispatch.hpp"
#include "maps.hpp"
#include "plan_options.hpp"
#include "solve_guard.hpp"

namespace ghpf::python {

template <int D>
BasicDriftField<D> drift_from_array(const py::handle& array, const Geometry<D>& g) {
  py::module_ numpy = py::module_::import("numpy");
  py::array source = numpy.attr("asarray")(array);
  bool fits = source.ndim() == D + 1 && source.shape(D) == D;
  std::string grid;
  for (int axis = D - 1; axis >= 0; --axis) {
    fits = fits && source.ndim() == D + 1 && source.shape(D - 1 - axis) == g.extent(axis);
    grid += std::to_string(g.extent(axis)) + (axis > 0 ? " x " : "");
  }
  if (!fits) {
    throw Error(ErrorCode::kUsage,
                std::string(D == 2 ? "drift must be an (ny, nx, 2) array of (east, north) m/s"
                                   : "drift must be an (nz, ny, nx, 3) array of (east, north, "
                                     "up) m/s") +
                    " on the " + kGridWord<D> + "'s " + grid + " grid, got shape " +
                    py::str(source.attr("shape")).cast<std::string>());
  }
  BasicDriftField<D> drift(g);
  const py::capsule unowned(&drift, [](void*) {});
  numpy.attr("copyto")(vector_field_view(drift, unowned, true), source,
                       py::arg("casting") = "same_kind");
  validate_drift(drift);
  return drift;
}
template DriftField drift_from_array<2>(const py::handle&, const GridGeometry&);
template VolumeDriftField drift_from_array<3>(const py::handle&, const VolumeGeometry&);

namespace {

Rotation rotation_from(const std::string& name) {
  if (name == "ccw") return Rotation::kCounterClockwise;
  if (name == "cw") return Rotation::kClockwise;
  throw Error(ErrorCode::kUsage, "rotation: unknown '" + name + "' (ccw or cw)");
}

py::dict iterate_dict(const DriftIterate& it) {
  py::dict d;
  d["iteration"] = it.iteration;
  d["residual"] = it.residual;
  d["change"] = it.change;
  d["damping"] = it.damping;
  d["linear_iterations"] = it.linear_iterations;
  return d;
}

void bind_generators(py::module_& m) {
  m.def(
      "uniform_drift",
      [](const py::handle& p, const py::handle& velocity, std::optional<double> resolution,
         const py::object& origin) {
        return on_fitness(p, resolution, origin, [&](const auto& fitness) -> py::object {
          constexpr int D = std::decay_t<decltype(fitness)>::dim;
          return take_vector_field(
              uniform_drift(fitness.geometry(), point_from<D>(velocity, "velocity")));
        });
      },
      py::arg("p"), py::arg("velocity"), py::kw_only(), py::arg("resolution") = py::none(),
      py::arg("origin") = py::none(),
      "The same drift velocity (east, north) in m/s at every cell of p's grid (a ghpf.Map, or "
      "an array placed by resolution, metres, and origin, metres): an (ny, nx, 2) array. For a "
      "volume (a ghpf.Volume or a 3D array) velocity is (east, north, up) and the drift "
      "(nz, ny, nx, 3).");
  m.def(
      "vortex_drift",
      [](const py::handle& p, const std::string& rotation, double strength,
         std::optional<double> resolution, const py::object& origin) {
        const Rotation r = rotation_from(rotation);
        return on_fitness(p, resolution, origin, [&](const auto& fitness) -> py::object {
          return take_vector_field(vortex_drift(fitness.geometry(), r, strength));
        });
      },
      py::arg("p"), py::arg("rotation") = "ccw", py::arg("strength") = 1.0, py::kw_only(),
      py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
      "Solid-body rotation about the map centre ('ccw' or 'cw'): |Psi| = strength m/s on the "
      "inscribed circle, 0 at the centre (Fig. 20). An (ny, nx, 2) array, m/s. For a volume: "
      "about the vertical axis through its centre, every layer alike, up component 0, "
      "(nz, ny, nx, 3).");
  m.def(
      "random_drift",
      [](const py::handle& p, std::uint64_t seed, double correlation,
         std::optional<double> resolution, const py::object& origin) {
        return on_fitness(p, resolution, origin, [&](const auto& fitness) -> py::object {
          return take_vector_field(random_drift(fitness.geometry(), seed, correlation));
        });
      },
      py::arg("p"), py::arg("seed"), py::arg("correlation") = 0.0, py::kw_only(),
      py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
      "Smoothed Gaussian noise scaled to a largest |Psi| of 1 m/s (Fig. 21); correlation: "
      "length in metres (<= 0: a tenth of the shorter map side). An (ny, nx, 2) array, m/s; "
      "for a volume three smoothed components, (nz, ny, nx, 3).");
}

template <int D>
void bind_plan_result(py::module_& m, const char* name, const char* doc) {
  using R = BasicDriftPlanResult<D>;
  py::class_<R>(m, name, doc)
      .def_property_readonly(
          "aware", [](R& r) -> BasicPlanResult<D>& { return r.aware; },
          py::return_value_policy::reference_internal,
          D == 2 ? "PlanResult on the drift-aware field of eq. (17)"
                 : "VolumePlanResult on the drift-aware field of eq. (17)")
      .def_property_readonly(
          "blind", [](R& r) -> BasicPlanResult<D>& { return r.blind; },
          py::return_value_policy::reference_internal,
          D == 2 ? "PlanResult on the plain GHPF of the same map"
                 : "VolumePlanResult on the plain GHPF of the same volume")
      .def_property_readonly(
          "utility",
          [](py::object self) { return field_view(self.cast<R&>().utility, self, false); },
          D == 2 ? "the drift utility of eq. (15) of the returned V, (ny, nx), in [0, 1] (no copy)"
                 : "the drift utility of eq. (15) of the returned V, (nz, ny, nx), in [0, 1] "
                   "(no copy)")
      .def_readonly("report", &R::report);
}

void bind_drift_results(py::module_& m) {
  py::class_<DriftReport>(m, "DriftReport", "The outer (Picard) iteration of eq. (17).")
      .def_readonly("outer_iterations", &DriftReport::outer_iterations)
      .def_readonly("residual", &DriftReport::residual, "relative residual of eq. (17)")
      .def_readonly("change", &DriftReport::change, "last max |V_k - V_(k-1)|")
      .def_readonly("converged", &DriftReport::converged)
      .def_readonly("linear_solves", &DriftReport::linear_solves)
      .def_readonly("linear_iterations", &DriftReport::linear_iterations)
      .def_property_readonly(
          "history",
          [](const DriftReport& r) {
            py::list out;
            for (const DriftIterate& it : r.history) out.append(iterate_dict(it));
            return out;
          },
          "one dict per outer iteration: iteration, residual, change, damping, "
          "linear_iterations");
  bind_plan_result<2>(m, "DriftPlanResult",
                      "plan_drift's answer: the drift-aware and the drift-blind plans.");
  bind_plan_result<3>(m, "VolumeDriftPlanResult",
                      "plan_drift's answer on a volume: the drift-aware and the drift-blind "
                      "plans.");
}

py::object plan_drift(const py::handle& p, const py::handle& start, const py::handle& goal,
                      const py::handle& drift_array, std::optional<double> resolution,
                      const py::object& origin, double floor, const std::string& solver, double tol,
                      double abs_tol, int max_iter, double min_utility, double damping,
                      double residual_tol, double change_tol, int max_outer, double forcing,
                      int anderson_depth, py::object progress, double step_cells,
                      double min_step_cells, double stall_cells, double goal_radius_cells) {
  DriftOptions options;
  options.potential = potential_options(floor, solver, tol, abs_tol, max_iter);
  options.min_utility = min_utility;  // solve_drift_potential checks the outer options
  options.damping = damping;
  options.residual_tol = residual_tol;
  options.change_tol = change_tol;
  options.max_outer = max_outer;
  options.forcing = forcing;
  options.anderson_depth = anderson_depth;
  const TraceOptions trace =
      trace_options(step_cells, min_step_cells, stall_cells, goal_radius_cells);
  return on_fitness(p, resolution, origin, [&](const auto& fitness) -> py::object {
    constexpr int D = std::decay_t<decltype(fitness)>::dim;
    const BasicDriftField<D> drift = drift_from_array(drift_array, fitness.geometry());
    const Vec<D> from = point_from<D>(start, "start");
    const Vec<D> to = point_from<D>(goal, "goal");
    SolveGuard guard(std::move(progress));
    return py::cast(guarded(guard, [&](const SolveControl& control) {
      return plan_with_drift(fitness, from, to, drift, options, trace, control);
    }));
  });
}

}  // namespace

void bind_drift(py::module_& m) {
  bind_generators(m);
  bind_drift_results(m);
  const DriftOptions dd;
  const TraceOptions td;
  m.def(
      "plan_drift", &plan_drift, py::arg("p"), py::arg("start"), py::arg("goal"), py::arg("drift"),
      py::kw_only(), py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
      py::arg("floor") = dd.potential.floor, py::arg("solver") = dd.potential.solver,
      py::arg("tol") = dd.potential.solver_params.rel_tol,
      py::arg("abs_tol") = dd.potential.solver_params.abs_tol,
      py::arg("max_iter") = dd.potential.solver_params.max_iterations,
      py::arg("min_utility") = dd.min_utility, py::arg("damping") = dd.damping,
      py::arg("residual_tol") = dd.residual_tol, py::arg("change_tol") = dd.change_tol,
      py::arg("max_outer") = dd.max_outer, py::arg("forcing") = dd.forcing,
      py::arg("anderson_depth") = dd.anderson_depth, py::arg("progress") = py::none(),
      py::arg("step_cells") = td.step_cells, py::arg("min_step_cells") = td.min_step_cells,
      py::arg("stall_cells") = td.stall_cells, py::arg("goal_radius_cells") = td.goal_radius_cells,
      R"(Plans with the drift-sensitive GHPF (eq. 17, docs/drift.md): P depends on the angle
between -grad V and the drift Psi, solved as a damped, Anderson-accelerated fixed point.
drift: (ny, nx, 2) array of (east, north) m/s on p's grid (copied once), e.g. from
uniform_drift, vortex_drift or random_drift. Returns a DriftPlanResult with .aware and .blind
PlanResults (paths in world metres), .utility and .report.
A volume (a ghpf.Volume or a 3D array, origin (x, y, z)) takes start and goal (x, y, z), a drift
(nz, ny, nx, 3) of (east, north, up) m/s and returns a VolumeDriftPlanResult (VolumePlanResults).
Outer options: min_utility (0, 1], damping (0, 1], residual_tol, change_tol, max_outer, forcing
(inner tolerance factor), anderson_depth; the linear and trace options are those of plan.
progress(iteration, relative_residual) sees every inner solver iteration. The GIL is released;
Ctrl-C raises KeyboardInterrupt.)");
}

}  // namespace ghpf::python
