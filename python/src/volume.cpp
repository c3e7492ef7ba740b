// SPDX-License-Identifier: Apache-2.0
// Volumes (3D, z up): ghpf.Volume, load_volume, solve_volume, plan_volume. Arrays are indexed
// [layer k, row j, column i], k = 0 the bottom, j = 0 the south edge.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>
#include <tuple>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/limits.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "plan_options.hpp"
#include "session_cells.hpp"
#include "solve_guard.hpp"

namespace ghpf::python {
namespace {

namespace fs = std::filesystem;
using Triple = std::tuple<double, double, double>;
using io::LoadedVolume;

static_assert(std::is_standard_layout_v<Vec3> && sizeof(Vec3) == 3 * sizeof(double));

Vec3 vec3(const Triple& t) {
  return {std::get<0>(t), std::get<1>(t), std::get<2>(t)};
}
py::tuple tuple3(Vec3 v) {
  return py::make_tuple(v.x, v.y, v.z);
}
py::tuple voxel_tuple(VoxelIndex c) {
  return py::make_tuple(c.i, c.j, c.k);
}

template <class T>
py::array volume_view(VolumeField<T>& field, py::handle owner, bool writable) {
  using Element = std::conditional_t<std::is_enum_v<T>, std::uint8_t, T>;
  const VolumeGeometry& g = field.geometry();
  const auto s = static_cast<py::ssize_t>(sizeof(T));
  const py::ssize_t nx = g.nx, ny = g.ny, nz = g.nz;
  py::array a(py::dtype::of<Element>(), {nz, ny, nx}, {ny * nx * s, nx * s, s},
              reinterpret_cast<const Element*>(field.storage().data()), owner);
  if (!writable)
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array path3_view(const std::vector<Vec3>& points, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(points.size());
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a(py::dtype::of<double>(), {n, py::ssize_t{3}}, {3 * d, d},
              points.empty() ? nullptr : &points.front().x, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

Vec3 point3_from(const py::handle& object, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!a || a.ndim() != 1 || a.size() != 3) {
    throw Error(ErrorCode::kUsage, std::string(what) + " must be a point (x, y, z) in metres");
  }
  return {a.at(0), a.at(1), a.at(2)};
}

LoadedVolume volume_from_array(const py::handle& array, double resolution, Triple origin) {
  py::module_ numpy = py::module_::import("numpy");
  py::array source = numpy.attr("asarray")(array);
  if (source.ndim() != 3 || source.size() == 0) {
    throw Error(ErrorCode::kFormat,
                "P must be a non-empty 3D array indexed [layer k, row j, column i], got shape " +
                    py::str(source.attr("shape")).cast<std::string>());
  }
  check_volume_size(source.shape(2), source.shape(1), source.shape(0), "P");
  VolumeGeometry g;
  g.nz = static_cast<int>(source.shape(0));
  g.ny = static_cast<int>(source.shape(1));
  g.nx = static_cast<int>(source.shape(2));
  g.resolution = resolution;
  g.origin = vec3(origin);
  LoadedVolume out{FitnessVolume(g), "array"};
  const py::capsule unowned(&out, [](void*) {});
  numpy.attr("copyto")(volume_view(out.fitness, unowned, true), source,
                       py::arg("casting") = "same_kind");
  validate_fitness(out.fitness, "P");
  return out;
}

// P as solve_volume/plan_volume take it: a ghpf.Volume in place or a 3D array (one copy).
class VolumeArg {
 public:
  VolumeArg(const py::handle& p, std::optional<double> resolution, std::optional<Triple> origin) {
    if (py::isinstance<LoadedVolume>(p)) {
      if (resolution || origin) {
        throw Error(ErrorCode::kUsage, std::string(resolution ? "resolution" : "origin") +
                                           " applies to P given as an array; a ghpf.Volume "
                                           "places itself");
      }
      volume_ = &p.cast<const LoadedVolume&>().fitness;
      return;
    }
    owned_ =
        volume_from_array(p, resolution.value_or(1.0), origin.value_or(Triple{0, 0, 0})).fitness;
  }
  const FitnessVolume& volume() const { return volume_ != nullptr ? *volume_ : owned_; }

 private:
  const FitnessVolume* volume_ = nullptr;
  FitnessVolume owned_;
};

LoadedVolume load(const fs::path& path, const std::string& format, std::optional<double> resolution,
                  std::optional<Triple> origin) {
  io::VolumeLoadOptions options;
  options.format = io::volume_format(format);
  options.resolution = resolution;
  if (origin) options.origin = vec3(*origin);
  return io::load_volume(path, options);
}

void bind_volume_class(py::module_& m) {
  py::class_<LoadedVolume>(m, "Volume",
                           "A fitness volume: P in [0, 1] per voxel and its placement.")
      .def(py::init(&volume_from_array), py::arg("p"), py::arg("resolution") = 1.0,
           py::arg("origin") = Triple{0.0, 0.0, 0.0},
           "Copies the 3D array p (indexed [layer k, row j, column i], k = 0 the bottom, j = 0 "
           "the south) once. resolution: metres per voxel side; origin: (x, y, z) metres of the "
           "lower south-west corner of voxel (0, 0, 0).")
      .def_property_readonly(
          "p",
          [](py::object self) {
            return volume_view(self.cast<LoadedVolume&>().fitness, self, true);
          },
          "P as a writable (nz, ny, nx) float64 view of the volume's storage (no copy)")
      .def_property_readonly(
          "kind", [](const LoadedVolume& v) { return v.kind; },
          "'movingai3d', 'npy', 'vtk' or 'array'")
      .def_property_readonly(
          "resolution", [](const LoadedVolume& v) { return v.fitness.geometry().resolution; },
          "metres per voxel side")
      .def_property_readonly(
          "origin", [](const LoadedVolume& v) { return tuple3(v.fitness.geometry().origin); },
          "(x, y, z) metres of the lower south-west corner of voxel (0, 0, 0)")
      .def_property_readonly(
          "shape",
          [](const LoadedVolume& v) {
            const VolumeGeometry& g = v.fitness.geometry();
            return py::make_tuple(g.nz, g.ny, g.nx);
          },
          "(nz, ny, nx)")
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

void bind_volume_results(py::module_& m) {
  py::class_<VolumePotential>(m, "VolumePotential", "The solved V of eq. (10) on a volume.")
      .def_property_readonly(
          "v",
          [](py::object self) { return volume_view(self.cast<VolumePotential&>().v, self, false); },
          "read-only (nz, ny, nx) float64 view of V (no copy)")
      .def_property_readonly(
          "state",
          [](py::object self) {
            return volume_view(self.cast<VolumePotential&>().state, self, false);
          },
          "(nz, ny, nx) uint8: 0 forbidden, 1 excluded, 2 active, 3 start, 4 goal")
      .def_property_readonly("start_voxel",
                             [](const VolumePotential& p) { return voxel_tuple(p.start); })
      .def_property_readonly("goal_voxel",
                             [](const VolumePotential& p) { return voxel_tuple(p.goal); })
      .def_readonly("unknowns", &VolumePotential::unknowns)
      .def_readonly("forbidden_voxels", &VolumePotential::forbidden_cells)
      .def_readonly("excluded_voxels", &VolumePotential::excluded_cells)
      .def_readonly("report", &VolumePotential::report);
  py::class_<VolumePlanResult>(m, "VolumePlanResult", "plan_volume's answer.")
      .def_property_readonly(
          "path",
          [](py::object self) {
            return path3_view(self.cast<VolumePlanResult&>().path.points, self);
          },
          "read-only (N, 3) float64 view, (x, y, z) world metres from start to goal")
      .def_property_readonly("reached_goal",
                             [](const VolumePlanResult& r) { return r.path.reached_goal(); })
      .def_readonly("metrics", &VolumePlanResult::metrics)
      .def_property_readonly(
          "report", [](VolumePlanResult& r) -> SolveReport& { return r.potential.report; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "potential", [](VolumePlanResult& r) -> VolumePotential& { return r.potential; },
          py::return_value_policy::reference_internal);
}

VolumePotential solve_volume(const py::handle& p, const py::handle& start, const py::handle& goal,
                             std::optional<double> resolution, std::optional<Triple> origin,
                             double floor, const std::string& solver, double tol, double abs_tol,
                             int max_iter, py::object progress, const std::string& setting,
                             double gamma, const std::string& objective, double epsilon) {
  const VolumeArg volume(p, resolution, origin);
  PotentialOptions options = potential_options(floor, solver, tol, abs_tol, max_iter, gamma);
  options.setting = setting_from(setting);
  set_objective(options, objective, epsilon);
  const VolumeGeometry& g = volume.volume().geometry();
  const VoxelIndex t = locate(g, point3_from(goal, "goal"), "goal");
  SolveGuard guard(std::move(progress));
  // As solve() on a map: the start-free fields are solved towards the goal alone.
  if (!needs_start(options.setting) || options.objective == Objective::kRisk) {
    if (!start.is_none()) locate(g, point3_from(start, "start"), "start");
    return guarded(guard, [&](const SolveControl& control) {
      return solve_goal_potential(volume.volume(), t, options, control);
    });
  }
  if (start.is_none()) {
    throw Error(ErrorCode::kUsage, "start: the neumann setting needs a start (its source)");
  }
  const VoxelIndex s = locate(g, point3_from(start, "start"), "start");
  return guarded(guard, [&](const SolveControl& control) {
    return solve_potential(volume.volume(), s, t, options, control);
  });
}

VolumePlanResult plan_volume(const py::handle& p, const py::handle& start, const py::handle& goal,
                             std::optional<double> resolution, std::optional<Triple> origin,
                             double floor, const std::string& solver, double tol, double abs_tol,
                             int max_iter, py::object progress, double step_cells,
                             double min_step_cells, double stall_cells, double goal_radius_cells,
                             const std::string& setting, double gamma, const std::string& objective,
                             double epsilon) {
  const VolumeArg volume(p, resolution, origin);
  const PlanOptions options =
      plan_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, step_cells,
                   min_step_cells, stall_cells, goal_radius_cells, objective, epsilon);
  const Vec3 from = point3_from(start, "start");
  const Vec3 to = point3_from(goal, "goal");
  SolveGuard guard(std::move(progress));
  VolumePlanResult r = guarded(guard, [&](const SolveControl& control) {
    return plan(volume.volume(), from, to, options, control);
  });
  if (!r.path.reached_goal()) {
    throw Error(ErrorCode::kInternal, "the traced path stopped before the goal (" +
                                          std::to_string(r.path.points.size()) + " points)");
  }
  return r;
}

VolumePlanner make_volume_planner(const py::handle& p, std::optional<double> resolution,
                                  std::optional<Triple> origin, const std::string& setting,
                                  double gamma, double floor, const std::string& solver, double tol,
                                  double abs_tol, int max_iter, double step_cells,
                                  double min_step_cells, double stall_cells,
                                  double goal_radius_cells, const std::string& objective,
                                  double epsilon) {
  const VolumeArg volume(p, resolution, origin);
  const PlanOptions options =
      plan_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, step_cells,
                   min_step_cells, stall_cells, goal_radius_cells, objective, epsilon);
  return VolumePlanner(volume.volume(), options);
}

void bind_volume_planner(py::module_& m) {
  using Voxel = std::tuple<int, int, int>;
  const PotentialOptions pd;
  const TraceOptions td;
  py::class_<VolumePlanner>(m, "VolumePlanner",
                            "ghpf.Planner in a volume: the same session, (x, y, z) metres and "
                            "(i, j, k) voxels; plan() returns the session's own VolumePlanResult.")
      .def(py::init(&make_volume_planner), py::arg("p"), py::kw_only(),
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
          [](VolumePlanner& s, const py::handle& x) { s.set_start(point3_from(x, "start")); },
          py::arg("start"), "Start at (x, y, z) metres (errors as Planner.set_start).")
      .def(
          "set_goal",
          [](VolumePlanner& s, const py::handle& x) { s.set_goal(point3_from(x, "goal")); },
          py::arg("goal"), "Goal at (x, y, z) metres.")
      .def("update_cells", &update_session_cells<3>, py::arg("cells"), py::arg("values"),
           "Sets P at voxels (an (N, 3) array of (i, j, k)) to values (N,).")
      .def(
          "update_box",
          [](VolumePlanner& s, Voxel lo, Voxel hi, double value) {
            s.update_box({std::get<0>(lo), std::get<1>(lo), std::get<2>(lo)},
                         {std::get<0>(hi), std::get<1>(hi), std::get<2>(hi)}, value);
          },
          py::arg("lo"), py::arg("hi"), py::arg("value"),
          "Sets P = value in the voxels lo <= (i, j, k) <= hi.")
      .def(
          "plan",
          [](VolumePlanner& s, py::object progress) -> const VolumePlanResult& {
            SolveGuard guard(std::move(progress));
            return *guarded(guard, [&](const SolveControl& control) { return &s.plan(control); });
          },
          py::arg("progress") = py::none(), py::return_value_policy::reference_internal,
          "Plans, reusing what the changes left valid (see report).")
      .def_property_readonly(
          "report", [](const VolumePlanner& s) { return s.report(); },
          "The SessionReport of the last plan()")
      .def_property_readonly(
          "map",
          [](py::object self) {
            auto& s = self.cast<VolumePlanner&>();
            return volume_view(const_cast<FitnessVolume&>(s.map()), self, false);
          },
          "The session's P, a read-only (nz, ny, nx) view");
}

}  // namespace

void bind_volume(py::module_& m) {
  bind_volume_class(m);
  bind_volume_results(m);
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
        py::arg("epsilon") = pd.epsilon_cells,
        "plan on a volume: solve, trace (trace options in voxels), score. start, goal (x, y, z) "
        "world metres. Returns a VolumePlanResult with .path an (N, 3) array of metres.");
}

}  // namespace ghpf::python
