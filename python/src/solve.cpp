// SPDX-License-Identifier: Apache-2.0
// ghpf.solve, plan, trace, policy. Solves run with the GIL released; Ctrl-C stops them. The
// bodies of solve and plan are solve.hpp's, shared with solve_volume and plan_volume.
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/error.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "maps.hpp"
#include "plan_options.hpp"
#include "solve.hpp"

namespace ghpf::python {
namespace {

using Pair = std::pair<double, double>;

Potential solve(const py::handle& p, const py::handle& start, const py::handle& goal,
                std::optional<double> resolution, std::optional<Pair> origin,
                const std::string& setting, double gamma, double floor, const std::string& solver,
                double tol, double abs_tol, int max_iter, py::object progress,
                const std::string& objective, double epsilon, const std::string& risk_faces) {
  const FitnessArg map(p, resolution, origin);
  PotentialOptions options =
      solve_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, objective, epsilon);
  set_risk_faces(options, risk_faces);
  return solve_grid(map.map(), start, goal, options, std::move(progress));
}

PlanResult plan_py(const py::handle& p, const py::handle& start, const py::handle& goal,
                   std::optional<double> resolution, std::optional<Pair> origin,
                   const std::string& setting, double gamma, double floor,
                   const std::string& solver, double tol, double abs_tol, int max_iter,
                   py::object progress, double step_cells, double min_step_cells,
                   double stall_cells, double goal_radius_cells, const std::string& objective,
                   double epsilon, int fan, const std::string& risk_faces) {
  const FitnessArg map(p, resolution, origin);
  PlanOptions options =
      plan_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, step_cells,
                   min_step_cells, stall_cells, goal_radius_cells, objective, epsilon);
  set_risk_faces(options.potential, risk_faces);
  options.trace.fan = fan;
  return plan_grid(map.map(), start, goal, options, std::move(progress));
}

template <int D>
BasicTracedPath<D> trace_py(const BasicPotential<D>& potential, const py::handle& start,
                            const py::handle& goal, double step_cells, double min_step_cells,
                            double stall_cells, double goal_radius_cells) {
  const TraceOptions options =
      trace_options(step_cells, min_step_cells, stall_cells, goal_radius_cells);
  const Vec<D> from = point_from<D>(start, "start");
  const Vec<D> to = point_from<D>(goal, "goal");
  py::gil_scoped_release release;
  const Policy<D> policy(potential);
  return trace_path(potential, policy, from, to, options);
}

template <int D>
py::array policy_py(const BasicPotential<D>& potential, const py::handle& points) {
  if (points.is_none()) {
    Field<Vec<D>, D> u;
    {
      py::gil_scoped_release release;
      u = Policy<D>(potential).at_cell_centres();
    }
    return take_vector_field<D>(std::move(u));
  }
  const std::vector<Vec<D>> at = points_from<D>(points, "points");
  py::array_t<double> out({static_cast<py::ssize_t>(at.size()), py::ssize_t{D}});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    const Policy<D> policy(potential);
    const Geometry<D>& g = potential.v.geometry();
    for (std::size_t k = 0; k < at.size(); ++k) {
      // at_grid is in 1/cell; per metre divides by the cell side.
      const Vec<D> u = policy.at_grid(g.world_to_grid(at[k]));
      for (int axis = 0; axis < D; ++axis) o[D * k + axis] = u[axis] / g.resolution;
    }
  }
  return out;
}

}  // namespace

void bind_solve(py::module_& m) {
  const PotentialOptions pd;
  const TraceOptions td;
  m.def("solver_names", &solver_names, "Names of the linear solvers: 'mg', 'cg'.");
  m.def("solve", &solve, py::arg("p"), py::arg("start").none(true), py::arg("goal"), py::kw_only(),
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        py::arg("setting") = std::string(hpf_setting_name(pd.setting)), py::arg("gamma") = pd.gamma,
        py::arg("floor") = pd.floor, py::arg("solver") = pd.solver,
        py::arg("tol") = pd.solver_params.rel_tol, py::arg("abs_tol") = pd.solver_params.abs_tol,
        py::arg("max_iter") = pd.solver_params.max_iterations, py::arg("progress") = py::none(),
        py::arg("objective") = std::string(objective_name(pd.objective)),
        py::arg("epsilon") = pd.epsilon_cells,
        py::arg("risk_faces") = std::string(risk_faces_name(pd.risk_faces)),
        R"(Solves div(P grad V) = 0 with V = 1 at the start cell, V = 0 at the goal cell and no
flux through the map edge (eq. 10). Returns a Potential (numpy.asarray(it) is V).

p: a ghpf.Map (used in place), or a 2D array indexed [row j, column i], row 0 the south edge
  (copied once; placed by resolution, metres per cell, default 1, and origin, (x, y) metres of
  the lower-left corner, default (0, 0)).
start, goal: (x, y) world metres; start may be None in the start-free settings.
setting: the HPF setting of Fig. 7 (docs/settings.md): 'neumann' (eq. 10: source at the start,
  sink at the goal, no flux through the edge), or the start-free 'neumann-inflow' (equal inflow
  through the map edge), 'dirichlet' (V = 1 on the edge and at P = 0 faces) and 'biharmonic'
  (del^4 V = 0, clamped; only solver 'mg', at most 512^2 unknowns), each with V = 0 at the goal.
gamma: sharper paths, solve with the conductivity sigma = P**gamma (dimensionless, in [1, 16];
  1 is eq. 10 as it stands; positive P**gamma is kept >= 1e-30 so P > 0 cells stay admissible).
floor: solve with max(P**gamma, floor), a field inside P = 0 regions (0 keeps them forbidden).
solver: 'mg' (aggregation multigrid CG) or 'cg' (Jacobi CG).
tol, abs_tol: stop at ||b - A x|| <= max(tol ||b||, abs_tol); max_iter: 0 = solver default.
progress: None or callable(iteration, relative_residual), called with the GIL; whatever it
  raises stops the solve and propagates.
objective: 'harmonic' (the above, the default) or 'risk': the screened field u - eps^2
  div(P^2 grad u) = 0, u = 1 at the goal, V = -eps ln u (metres of risk to the goal, 0 there),
  whose paths approach the least risk of eq. 5; start-free (start may be None), needs gamma 1,
  floor 0, setting 'neumann'; solver and tol are not used.
epsilon: the risk objective's screening length eps in cells (0 = 3.5).
risk_faces: the risk objective's face conductances (`ghpf plan --risk-faces`): 'mean' (P^2, the
  default), 'fitted' (exponentially fitted, exact for any epsilon) or 'fitted9' (fitted, 9-point
  stencil); docs/benchmarks.md measured objective='risk', risk_faces='fitted9', epsilon=0.5 best.
The GIL is released during the solve; Ctrl-C stops it with KeyboardInterrupt.
Raises UsageError, InvalidMapError, InvalidProblemError, NoPathError, NotConvergedError.)");
  m.def("plan", &plan_py, py::arg("p"), py::arg("start"), py::arg("goal"), py::kw_only(),
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        py::arg("setting") = std::string(hpf_setting_name(pd.setting)), py::arg("gamma") = pd.gamma,
        py::arg("floor") = pd.floor, py::arg("solver") = pd.solver,
        py::arg("tol") = pd.solver_params.rel_tol, py::arg("abs_tol") = pd.solver_params.abs_tol,
        py::arg("max_iter") = pd.solver_params.max_iterations, py::arg("progress") = py::none(),
        py::arg("step_cells") = td.step_cells, py::arg("min_step_cells") = td.min_step_cells,
        py::arg("stall_cells") = td.stall_cells,
        py::arg("goal_radius_cells") = td.goal_radius_cells,
        py::arg("objective") = std::string(objective_name(pd.objective)),
        py::arg("epsilon") = pd.epsilon_cells, py::arg("fan") = 0,
        py::arg("risk_faces") = std::string(risk_faces_name(pd.risk_faces)),
        R"(Plans as `ghpf plan` does: solve (see solve, same options, setting included; a start
is needed for the path in every setting), trace dx/ds = u/|u| from start to goal (eq. 11), score
the path (eq. 5). Returns a PlanResult with .path, an (N, 2)
array of world metres, .metrics, .report and .potential.

Trace options, in cells: step_cells (RK4 step), min_step_cells (smallest step before the
descent fallback), stall_cells (arc length without descent that counts as a stall),
goal_radius_cells (stop this close to the goal). objective, epsilon, risk_faces: as in solve.
fan: best of the fan (`ghpf plan --fan`): also trace from this many points a cell around the
start and keep the path of least risk (eq. 5); 0 = the start's streamline, at most 1024.)");
  m.def("trace", &trace_py<2>, py::arg("potential"), py::arg("start"), py::arg("goal"),
        py::kw_only(), py::arg("step_cells") = td.step_cells,
        py::arg("min_step_cells") = td.min_step_cells, py::arg("stall_cells") = td.stall_cells,
        py::arg("goal_radius_cells") = td.goal_radius_cells,
        "Traces a path down u = -grad V from start ((x, y) metres, any admissible cell) to goal "
        "on a solved Potential: one solve, many starts. Returns a Trace. Raises "
        "InvalidProblemError if start is not in an admissible cell.");
  m.def("trace", &trace_py<3>, py::arg("potential"), py::arg("start"), py::arg("goal"),
        py::kw_only(), py::arg("step_cells") = td.step_cells,
        py::arg("min_step_cells") = td.min_step_cells, py::arg("stall_cells") = td.stall_cells,
        py::arg("goal_radius_cells") = td.goal_radius_cells,
        "The same on a solved VolumePotential: (x, y, z) metres; returns a VolumeTrace.");
  m.def("policy", &policy_py<2>, py::arg("potential"), py::arg("points") = py::none(),
        "The navigation policy u = -grad V (eq. 11), 1/m, zero outside admissible cells. "
        "Without points: an (ny, nx, 2) float64 array of (u_x, u_y) at the cell centres (as "
        "`ghpf plan --policy` writes). With points, an (N, 2) array of (x, y) world metres: u "
        "there, interpolated from the face gradients, as an (N, 2) array.");
  m.def("policy", &policy_py<3>, py::arg("potential"), py::arg("points") = py::none(),
        "The same on a VolumePotential: (nz, ny, nx, 3) at the voxel centres, or (N, 3) at "
        "(N, 3) points.");
}

}  // namespace ghpf::python
