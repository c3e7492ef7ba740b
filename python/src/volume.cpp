// SPDX-License-Identifier: Apache-2.0
// Volumes (3D, z up): ghpf.Volume, load_volume, solve_volume, plan_volume, VolumePlanner. Arrays
// are indexed [layer k, row j, column i], k = 0 the bottom, j = 0 the south edge. The bodies are
// the maps' (maps.hpp, solve.hpp, session.hpp: one template over the dimension); what is here is
// what a volume says differently.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <string>
#include <tuple>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/plan/planner.hpp"
#include "maps.hpp"
#include "plan_options.hpp"
#include "session.hpp"
#include "solve.hpp"

namespace ghpf::python {
namespace {

namespace fs = std::filesystem;
using Triple = std::tuple<double, double, double>;
using io::LoadedVolume;

py::tuple tuple3(Vec3 v) {
  return py::make_tuple(v.x, v.y, v.z);
}

LoadedVolume load(const fs::path& path, const std::string& format, std::optional<double> resolution,
                  std::optional<Triple> origin) {
  io::VolumeLoadOptions options;
  options.format = io::volume_format(format);
  options.resolution = resolution;
  if (origin) options.origin = vec_of<3>(*origin);
  return io::load_volume(path, options);
}

void bind_volume_class(py::module_& m) {
  bind_grid_class<3>(
      m, {"Volume", "A fitness volume: P in [0, 1] per voxel and its placement.",
          "Copies the 3D array p (indexed [layer k, row j, column i], k = 0 the bottom, j = 0 "
          "the south) once. resolution: metres per voxel side; origin: (x, y, z) metres of the "
          "lower south-west corner of voxel (0, 0, 0).",
          "P as a writable (nz, ny, nx) float64 view of the volume's storage (no copy)",
          "'movingai3d', 'npy', 'vtk' or 'array'", "metres per voxel side",
          "(x, y, z) metres of the lower south-west corner of voxel (0, 0, 0)", "(nz, ny, nx)"})
      .def(
          "voxel_center",
          [](const LoadedVolume& v, int i, int j, int k) {
            return tuple3(v.fitness.geometry().cell_center({i, j, k}));
          },
          py::arg("i"), py::arg("j"), py::arg("k"),
          "World point (x, y, z), metres, of the centre of voxel (i, j, k).");
  m.def("load_volume", &load, py::arg("path"), py::arg("format") = "auto",
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        "Loads a volume as `ghpf plan` does: a MovingAI .3dmap, a 3D .npy or a VTK structured "
        "points file. format: 'auto', 'movingai3d', 'npy', 'vtk'. resolution (metres per voxel) "
        "and origin ((x, y, z) metres) place .npy and VTK files.");
}

VolumePotential solve_volume(const py::handle& p, const py::handle& start, const py::handle& goal,
                             std::optional<double> resolution, std::optional<Triple> origin,
                             double floor, const std::string& solver, double tol, double abs_tol,
                             int max_iter, py::object progress, const std::string& setting,
                             double gamma, const std::string& objective, double epsilon) {
  const VolumeArg volume(p, resolution, origin);
  return solve_grid(
      volume.map(), start, goal,
      solve_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, objective, epsilon),
      std::move(progress));
}

VolumePlanResult plan_volume(const py::handle& p, const py::handle& start, const py::handle& goal,
                             std::optional<double> resolution, std::optional<Triple> origin,
                             double floor, const std::string& solver, double tol, double abs_tol,
                             int max_iter, py::object progress, double step_cells,
                             double min_step_cells, double stall_cells, double goal_radius_cells,
                             const std::string& setting, double gamma, const std::string& objective,
                             double epsilon, int fan) {
  const VolumeArg volume(p, resolution, origin);
  PlanOptions options =
      plan_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, step_cells,
                   min_step_cells, stall_cells, goal_radius_cells, objective, epsilon);
  options.trace.fan = fan;
  return plan_grid(volume.map(), start, goal, options, std::move(progress));
}

void bind_volume_planner(py::module_& m) {
  bind_session<3>(
      m, {"VolumePlanner",
          "ghpf.Planner in a volume: the same session, (x, y, z) metres and "
          "(i, j, k) voxels; plan() returns the session's own VolumePlanResult.",
          "Start at (x, y, z) metres (errors as Planner.set_start).", "Goal at (x, y, z) metres.",
          "Sets P at voxels (an (N, 3) array of (i, j, k)) to values (N,).",
          "Sets P = value in the voxels lo <= (i, j, k) <= hi.",
          "Plans, reusing what the changes left valid (see report).",
          "The session's P, a read-only (nz, ny, nx) view"});
}

}  // namespace

void bind_volume(py::module_& m) {
  bind_volume_class(m);
  bind_volume_planner(m);
  const PotentialOptions pd;
  const TraceOptions td;
  m.def("solve_volume", &solve_volume, py::arg("p"), py::arg("start").none(true), py::arg("goal"),
        py::kw_only(), py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        py::arg("floor") = pd.floor, py::arg("solver") = pd.solver,
        py::arg("tol") = pd.solver_params.rel_tol, py::arg("abs_tol") = pd.solver_params.abs_tol,
        py::arg("max_iter") = pd.solver_params.max_iterations, py::arg("progress") = py::none(),
        py::arg("setting") = std::string(hpf_setting_name(pd.setting)), py::arg("gamma") = pd.gamma,
        py::arg("objective") = std::string(objective_name(pd.objective)),
        py::arg("epsilon") = pd.epsilon_cells,
        "solve on a volume (7-point eq. 10): p a ghpf.Volume or a 3D array [k, j, i] placed by "
        "resolution (metres) and origin ((x, y, z) metres); start, goal (x, y, z) metres (start "
        "may be None in the start-free settings and the risk objective). Options as solve "
        "(setting 'biharmonic' is 2D only: UsageError). Returns a VolumePotential.");
  m.def("plan_volume", &plan_volume, py::arg("p"), py::arg("start"), py::arg("goal"), py::kw_only(),
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        py::arg("floor") = pd.floor, py::arg("solver") = pd.solver,
        py::arg("tol") = pd.solver_params.rel_tol, py::arg("abs_tol") = pd.solver_params.abs_tol,
        py::arg("max_iter") = pd.solver_params.max_iterations, py::arg("progress") = py::none(),
        py::arg("step_cells") = td.step_cells, py::arg("min_step_cells") = td.min_step_cells,
        py::arg("stall_cells") = td.stall_cells,
        py::arg("goal_radius_cells") = td.goal_radius_cells,
        py::arg("setting") = std::string(hpf_setting_name(pd.setting)), py::arg("gamma") = pd.gamma,
        py::arg("objective") = std::string(objective_name(pd.objective)),
        py::arg("epsilon") = pd.epsilon_cells, py::arg("fan") = 0,
        "plan on a volume: solve, trace (trace options in voxels), score. start, goal (x, y, z) "
        "world metres. fan: as in plan. Returns a VolumePlanResult with .path an (N, 3) array "
        "of metres.");
}

}  // namespace ghpf::python
