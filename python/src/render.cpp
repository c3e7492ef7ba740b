// SPDX-License-Identifier: Apache-2.0
// ghpf.draw_plan and write_png: the picture `ghpf plan --png` writes, as an (H, W, 3) uint8
// array (row 0 the north edge, as in the image), and that array as a PNG.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "maps.hpp"

namespace ghpf::python {
namespace {

namespace fs = std::filesystem;
using Pair = std::pair<double, double>;

py::array take_image(render::RgbImage&& image) {
  auto owned = std::make_unique<render::RgbImage>(std::move(image));
  const py::capsule owner(owned.get(), [](void* i) { delete static_cast<render::RgbImage*>(i); });
  const render::RgbImage& im = *owned.release();  // the capsule owns it now
  const auto w = static_cast<py::ssize_t>(im.width);
  const auto h = static_cast<py::ssize_t>(im.height);
  return py::array(py::dtype::of<std::uint8_t>(), {h, w, py::ssize_t{3}},
                   {w * 3, py::ssize_t{3}, py::ssize_t{1}}, im.rgb.data(), owner);
}

std::vector<std::vector<Vec2>> paths_from(const py::handle& paths) {
  std::vector<std::vector<Vec2>> out;
  if (paths.is_none()) return out;
  for (const py::handle path : paths) out.push_back(points_from(path, "paths[k]"));
  return out;
}

/// A drift given as an (ny, nx, 2) array of m/s on the map's grid.
Field<Vec2> drift_from(const py::handle& drift, const GridGeometry& g) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(drift);
  if (!a || a.ndim() != 3 || a.shape(0) != g.ny || a.shape(1) != g.nx || a.shape(2) != 2) {
    throw Error(ErrorCode::kUsage, "drift must be an (ny, nx, 2) = (" + std::to_string(g.ny) +
                                       ", " + std::to_string(g.nx) +
                                       ", 2) array of m/s on the map's grid");
  }
  Field<Vec2> f(g);
  std::memcpy(static_cast<void*>(f.storage().data()), a.data(), f.size() * sizeof(Vec2));
  return f;
}

py::array draw_plan_py(const py::handle& p, const py::handle& plan, const py::handle& paths,
                       const py::handle& starts, const py::handle& goals, const py::handle& drift,
                       int size, int contours, bool arrows, bool colour,
                       std::optional<double> resolution, std::optional<Pair> origin) {
  // The renderer's own limits (plan_picture.cpp), checked here to name the Python keywords.
  if (size < 1 || size > 8192) {
    throw Error(ErrorCode::kUsage, "size must be in [1, 8192] pixels, got " + std::to_string(size));
  }
  if (contours < 0 || contours > 1000) {
    throw Error(ErrorCode::kUsage,
                "contours must be in [0, 1000], got " + std::to_string(contours));
  }
  const FitnessArg map(p, resolution, origin);
  render::PlanScene scene;
  scene.fitness = &map.map();
  const PlanResult* result = nullptr;
  if (py::isinstance<PlanResult>(plan)) {
    result = &plan.cast<const PlanResult&>();
    scene.potential = &result->potential;
    scene.paths.push_back(result->path.points);
  } else if (py::isinstance<Potential>(plan)) {
    scene.potential = &plan.cast<const Potential&>();
  } else if (!plan.is_none()) {
    throw Error(ErrorCode::kUsage, "plan must be None, a ghpf.PlanResult or a ghpf.Potential");
  }
  for (auto& path : paths_from(paths)) scene.paths.push_back(std::move(path));
  if (!starts.is_none()) scene.starts = points_from(starts, "starts");
  if (!goals.is_none()) scene.goals = points_from(goals, "goals");
  // As `ghpf plan --png`: a plan's own start and goal are marked unless others are given.
  if (result != nullptr && !result->path.points.empty()) {
    if (starts.is_none()) scene.starts.push_back(result->path.points.front());
    if (goals.is_none()) scene.goals.push_back(result->path.points.back());
  }
  std::optional<Field<Vec2>> drift_field;
  if (!drift.is_none()) {
    drift_field = drift_from(drift, map.map().geometry());
    scene.drift = &*drift_field;
  }
  render::PictureOptions options;
  options.max_side_px = size;
  options.contour_count = contours;
  options.arrows = arrows;
  options.potential_colour = colour;
  render::RgbImage image;
  {
    py::gil_scoped_release release;
    std::optional<Field<Vec2>> policy;
    if (arrows && scene.potential != nullptr && scene.drift == nullptr) {
      policy = PolicyField(*scene.potential).at_cell_centres();
      scene.policy = &*policy;
    }
    image = render::draw_plan(scene, options);
  }
  return take_image(std::move(image));
}

void write_png_py(const fs::path& file, const py::handle& image) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png") {
    throw Error(ErrorCode::kUsage, "file '" + file.string() + "' must end in .png");
  }
  const auto a = py::array::ensure(image);
  if (!a || a.ndim() != 3 || a.shape(2) != 3 || a.shape(0) < 1 || a.shape(1) < 1 ||
      !a.dtype().is(py::dtype::of<std::uint8_t>())) {
    throw Error(ErrorCode::kUsage,
                "image must be a non-empty (H, W, 3) uint8 array of RGB, row 0 the top");
  }
  const auto c = py::array_t<std::uint8_t, py::array::c_style>::ensure(a);
  render::RgbImage out;
  out.height = static_cast<int>(c.shape(0));
  out.width = static_cast<int>(c.shape(1));
  out.rgb.assign(c.data(), c.data() + c.size());
  py::gil_scoped_release release;
  io::write_png(file, out);
}

}  // namespace

void bind_render(py::module_& m) {
  const render::PictureOptions d;
  m.def("draw_plan", &draw_plan_py, py::arg("p"), py::arg("plan") = py::none(), py::kw_only(),
        py::arg("paths") = py::none(), py::arg("starts") = py::none(),
        py::arg("goals") = py::none(), py::arg("drift") = py::none(),
        py::arg("size") = d.max_side_px, py::arg("contours") = d.contour_count,
        py::arg("arrows") = d.arrows, py::arg("colour") = d.potential_colour,
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        R"(The picture of `ghpf plan --png`, north up: P as grey (white = 1), V as colour and
iso-lines, policy arrows, the paths, start and goal markers. Returns a new (H, W, 3) uint8 RGB
array, row 0 the NORTH edge (image order; the longest side is `size` pixels).

p: a ghpf.Map or a 2D array placed by resolution (metres per cell) and origin ((x, y) metres).
plan: None, a ghpf.Potential (colour, iso-lines, arrows) or a ghpf.PlanResult (that too, its path
  first and boldest, its start and goal marked unless starts/goals are given).
paths: more (N, 2) paths in world metres (drawn after the plan's, thinner).
starts, goals: (K, 2) world points, metres.
drift: an (ny, nx, 2) drift in m/s on p's grid: its arrows instead of the policy's.
contours: number of iso-V lines (0: none); arrows, colour: policy arrows, V tint on or off.
Raises UsageError for grids that do not match or sizes out of range.)");
  m.def("write_png", &write_png_py, py::arg("file"), py::arg("image"),
        "Writes an (H, W, 3) uint8 RGB array (row 0 the top, as draw_plan returns it) as a PNG, "
        "atomically (a temporary renamed into place). Raises UsageError, IoError.");
}

}  // namespace ghpf::python
