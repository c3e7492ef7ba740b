// SPDX-License-Identifier: Apache-2.0
// ghpf.Map (P with its placement), map files through ghpf::io, MovingAI scenarios, path files;
// the members ghpf.Map and ghpf.Volume share, written once over the dimension.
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

template <int D>
Loaded<D> from_array(const py::handle& p, double resolution, Coordinates<D> origin) {
  return {fitness_from_array<D>(p, resolution, vec_of<D>(origin)), "array"};
}

Pair pair(Vec2 v) {
  return {v.x, v.y};
}

// The origin and shape as each class has always returned them: (x, y) and (ny, nx) as typed
// pairs, (x, y, z) and (nz, ny, nx) as tuples.
template <int D>
auto origin_value(const Vec<D>& o) {
  if constexpr (D == 2) {
    return pair(o);
  } else {
    return py::make_tuple(o.x, o.y, o.z);
  }
}
template <int D>
auto shape_value(const Geometry<D>& g) {
  if constexpr (D == 2) {
    return std::pair(g.ny, g.nx);
  } else {
    return py::make_tuple(g.nz, g.ny, g.nx);
  }
}

void bind_map_class(py::module_& m) {
  bind_grid_class<2>(
      m, {"Map", "A fitness map: P in [0, 1] per cell and where the grid lies in the world.",
          "Copies the 2D array p (indexed [row j, column i], row 0 the SOUTH edge) once into "
          "the map. resolution: metres per cell side; origin: (x, y) of the lower-left corner "
          "of cell (0, 0), metres. Raises InvalidMapError for values outside [0, 1].",
          "P as a writable (ny, nx) float64 array over the map's own storage (no copy); row 0 "
          "is the south edge. Edits change the map.",
          "'nav2', 'image', 'movingai', 'npy' or 'array'", "metres per cell side",
          "(x, y) of the lower-left corner of cell (0, 0), metres", "(ny, nx): rows, columns"})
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

template <int D>
BasicFitnessArg<D>::BasicFitnessArg(const py::handle& p, std::optional<double> resolution,
                                    std::optional<Coordinates<D>> origin) {
  if (py::isinstance<Loaded<D>>(p)) {
    if (resolution || origin) {
      throw Error(ErrorCode::kUsage, std::string(resolution ? "resolution" : "origin") +
                                         " applies to P given as an array; a ghpf." +
                                         (D == 2 ? "Map" : "Volume") + " places itself");
    }
    map_ = &p.cast<const Loaded<D>&>().fitness;
    return;
  }
  owned_ = fitness_from_array<D>(p, resolution.value_or(1.0),
                                 vec_of<D>(origin.value_or(Coordinates<D>{})));
}

template class BasicFitnessArg<2>;
template class BasicFitnessArg<3>;

template <int D>
py::class_<Loaded<D>> bind_grid_class(py::module_& m, const GridClassDocs& docs) {
  py::class_<Loaded<D>> c(m, docs.name, docs.doc);
  c.def(py::init(&from_array<D>), py::arg("p"), py::arg("resolution") = 1.0,
        py::arg("origin") = Coordinates<D>{}, docs.init)
      .def_property_readonly(
          "p",
          [](py::object self) { return field_view(self.cast<Loaded<D>&>().fitness, self, true); },
          docs.p)
      .def_property_readonly(
          "kind", [](const Loaded<D>& grid) { return grid.kind; }, docs.kind)
      .def_property_readonly(
          "resolution", [](const Loaded<D>& grid) { return grid.fitness.geometry().resolution; },
          docs.resolution)
      .def_property_readonly(
          "origin",
          [](const Loaded<D>& grid) { return origin_value<D>(grid.fitness.geometry().origin); },
          docs.origin)
      .def_property_readonly(
          "shape", [](const Loaded<D>& grid) { return shape_value<D>(grid.fitness.geometry()); },
          docs.shape);
  return c;
}

template py::class_<LoadedMap> bind_grid_class<2>(py::module_&, const GridClassDocs&);
template py::class_<io::LoadedVolume> bind_grid_class<3>(py::module_&, const GridClassDocs&);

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
