// SPDX-License-Identifier: Apache-2.0
// ghpf.Map (P with its placement), map files through ghpf::io, MovingAI scenarios, path files.
#include "maps.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/map_loader.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/io/path_io.hpp"

namespace ghpf::python {
namespace {

namespace fs = std::filesystem;
using Pair = std::pair<double, double>;
using io::LoadedMap;

io::MapFormat map_format(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, io::MapFormat> kFormats = {
      {"auto", io::MapFormat::kAuto},
      {"nav2", io::MapFormat::kNav2Yaml},
      {"image", io::MapFormat::kImage},
      {"movingai", io::MapFormat::kMovingAi},
      {"npy", io::MapFormat::kNpy}};
  const auto it = kFormats.find(name);
  if (it == kFormats.end()) {
    throw Error(ErrorCode::kUsage,
                "format: unknown '" + name + "' (auto, nav2, image, movingai, npy)");
  }
  return it->second;
}

LoadedMap load(const fs::path& path, const std::string& format, double unknown,
               std::optional<double> resolution, std::optional<Pair> origin) {
  if (!(unknown >= 0.0 && unknown <= 1.0)) {
    throw Error(ErrorCode::kUsage, "unknown must lie in [0, 1]");
  }
  io::MapLoadOptions options;
  options.format = map_format(format);
  options.unknown_fitness = unknown;
  options.resolution = resolution;
  if (origin) options.origin = Vec2{origin->first, origin->second};
  LoadedMap map = io::load_map(path, options);
  // As `ghpf plan`: an override the loader would ignore is a mistake worth saying so.
  if ((map.kind == "nav2" || map.kind == "movingai") && (resolution || origin)) {
    throw Error(ErrorCode::kUsage, std::string(resolution ? "resolution" : "origin") +
                                       " applies to image and .npy maps; '" + path.string() +
                                       "' (" + map.kind + ") places itself");
  }
  return map;
}

LoadedMap from_array(const py::handle& p, double resolution, Pair origin) {
  return {fitness_from_array(p, resolution, {origin.first, origin.second}), "array"};
}

Pair pair(Vec2 v) {
  return {v.x, v.y};
}

void bind_map_class(py::module_& m) {
  py::class_<LoadedMap>(m, "Map",
                        "A fitness map: P in [0, 1] per cell and where the grid lies in the world.")
      .def(py::init(&from_array), py::arg("p"), py::arg("resolution") = 1.0,
           py::arg("origin") = Pair{0.0, 0.0},
           "Copies the 2D array p (indexed [row j, column i], row 0 the SOUTH edge) once into "
           "the map. resolution: metres per cell side; origin: (x, y) of the lower-left corner "
           "of cell (0, 0), metres. Raises InvalidMapError for values outside [0, 1].")
      .def_property_readonly(
          "p",
          [](py::object self) { return field_view(self.cast<LoadedMap&>().fitness, self, true); },
          "P as a writable (ny, nx) float64 array over the map's own storage (no copy); row 0 "
          "is the south edge. Edits change the map.")
      .def_property_readonly(
          "kind", [](const LoadedMap& map) { return map.kind; },
          "'nav2', 'image', 'movingai', 'npy' or 'array'")
      .def_property_readonly(
          "resolution", [](const LoadedMap& map) { return map.fitness.geometry().resolution; },
          "metres per cell side")
      .def_property_readonly(
          "origin", [](const LoadedMap& map) { return pair(map.fitness.geometry().origin); },
          "(x, y) of the lower-left corner of cell (0, 0), metres")
      .def_property_readonly(
          "shape",
          [](const LoadedMap& map) { return std::pair(map.fitness.ny(), map.fitness.nx()); },
          "(ny, nx): rows, columns")
      .def_property_readonly(
          "extent",
          [](const LoadedMap& map) {
            const GridGeometry& g = map.fitness.geometry();
            return py::make_tuple(g.lower_corner().x, g.upper_corner().x, g.lower_corner().y,
                                  g.upper_corner().y);
          },
          "(x_min, x_max, y_min, y_max) in metres, as matplotlib's imshow(extent=...) takes it "
          "with origin='lower'")
      .def(
          "cell_center",
          [](const LoadedMap& map, int i, int j) {
            return pair(map.fitness.geometry().cell_center({i, j}));
          },
          py::arg("i"), py::arg("j"),
          "World point (x, y), metres, of the centre of cell (i, j): column i, row j from the "
          "south edge.")
      .def(
          "cell_at",
          [](const LoadedMap& map, double x, double y) -> std::optional<std::pair<int, int>> {
            const auto c = map.fitness.geometry().cell_at({x, y});
            if (!c) return std::nullopt;
            return std::pair(c->i, c->j);
          },
          py::arg("x"), py::arg("y"),
          "The cell (i, j) holding world point (x, y) in metres, or None outside the map.")
      .def("__repr__", [](const LoadedMap& map) {
        const GridGeometry& g = map.fitness.geometry();
        return "<ghpf.Map " + map.kind + " " + std::to_string(g.nx) + " x " + std::to_string(g.ny) +
               " cells, " + py::str(py::float_(g.resolution)).cast<std::string>() + " m>";
      });
}

void bind_scenarios(py::module_& m) {
  py::class_<io::ScenarioEntry>(m, "Scenario", "One problem of a MovingAI .scen file.")
      .def_readonly("bucket", &io::ScenarioEntry::bucket)
      .def_readonly("map", &io::ScenarioEntry::map, "map file name as written in the .scen")
      .def_readonly("width", &io::ScenarioEntry::width)
      .def_readonly("height", &io::ScenarioEntry::height)
      .def_readonly("optimal_length", &io::ScenarioEntry::optimal_length,
                    "octile optimal length, cells")
      .def_property_readonly(
          "start_cell",
          [](const io::ScenarioEntry& e) {
            const CellIndex c = io::scenario_start_cell(e);
            return std::pair(c.i, c.j);
          },
          "(i, j) in ghpf cells: row j counted from the SOUTH edge (the file counts from the top)")
      .def_property_readonly(
          "goal_cell",
          [](const io::ScenarioEntry& e) {
            const CellIndex c = io::scenario_goal_cell(e);
            return std::pair(c.i, c.j);
          },
          "(i, j) in ghpf cells, row j from the south edge");
  m.def("read_scenarios", &io::read_movingai_scen, py::arg("path"),
        "The problems of a MovingAI .scen file (version 1 or 1.0).");
}

}  // namespace

FitnessArg::FitnessArg(const py::handle& p, std::optional<double> resolution,
                       std::optional<Pair> origin) {
  if (py::isinstance<LoadedMap>(p)) {
    if (resolution || origin) {
      throw Error(ErrorCode::kUsage, std::string(resolution ? "resolution" : "origin") +
                                         " applies to P given as an array; a ghpf.Map places "
                                         "itself");
    }
    map_ = &p.cast<const LoadedMap&>().fitness;
    return;
  }
  const Pair o = origin.value_or(Pair{0.0, 0.0});
  owned_ = fitness_from_array(p, resolution.value_or(1.0), {o.first, o.second});
}

void bind_maps(py::module_& m) {
  bind_map_class(m);
  m.def("load_map", &load, py::arg("path"), py::arg("format") = "auto",
        py::arg("unknown") = io::MapLoadOptions{}.unknown_fitness,
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        "Loads a map file as `ghpf plan --map` does: a nav2 .yaml (with its image), a .pgm/.png "
        "image (P = brightness), a MovingAI .map or a .npy (with its .npy.json sidecar). "
        "format: 'auto' (by extension), 'nav2', 'image', 'movingai', 'npy'. unknown: P of nav2 "
        "unknown cells. resolution (metres per cell) and origin ((x, y) metres) place images and "
        ".npy files. Raises IoError, FormatError, InvalidMapError, TooLargeError.");
  bind_scenarios(m);
  m.def(
      "write_path",
      [](const fs::path& file, const py::handle& path, const std::string& frame_id) {
        const std::vector<Vec2> points = points_from(path, "path");
        io::write_path(file, points, frame_id);
      },
      py::arg("file"), py::arg("path"), py::arg("frame_id") = "map",
      "Writes an (N, 2) path in world metres as nav_msgs/Path-shaped .json or as .csv (by "
      "extension), atomically (docs/formats.md).");
}

}  // namespace ghpf::python
