// SPDX-License-Identifier: Apache-2.0
// The map tools of `ghpf map` on NumPy arrays (docs/maptools.md). Layers are float64 arrays
// [row j, column i], row 0 south, NaN where a cell is unknown; each result is a new array that
// owns the C++ output (no copy out). Inputs are copied once: the tools read ghpf::Field, which
// owns its storage.
#include <pybind11/stl.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/error.hpp"
#include "ghpf/limits.hpp"
#include "ghpf/maptools/blur.hpp"
#include "ghpf/maptools/combine.hpp"
#include "ghpf/maptools/cost.hpp"
#include "ghpf/maptools/layer.hpp"
#include "ghpf/maptools/noise.hpp"
#include "ghpf/maptools/quantise.hpp"
#include "ghpf/maptools/risk.hpp"
#include "ghpf/maptools/terrain.hpp"
#include "maps.hpp"
#include "plan_options.hpp"

namespace ghpf::python {
namespace {

namespace mt = ghpf::maptools;
using Pair = std::pair<double, double>;

mt::Layer layer_from(const py::handle& array, const char* what, double resolution = 1.0) {
  require_positive(resolution, "resolution");
  return field_from_array(array, resolution, {}, what);
}

py::array occupancy_to_p(const py::handle& occupancy) {
  return take_field(mt::occupancy_values_to_layer(layer_from(occupancy, "occupancy")));
}

py::array costmap_to_p(const py::handle& cost) {
  return take_field(mt::costmap_to_layer(layer_from(cost, "cost")));
}

py::array fill_unknown_py(const py::handle& layer, double unknown) {
  FitnessMap p = mt::fill_unknown(layer_from(layer, "layer"), unknown, "layer");
  return take_field(std::move(p));
}

py::array blur_py(const py::handle& layer, double sigma, double resolution, int times) {
  require_positive(sigma, "sigma");
  if (times < 1 || times > 1000) {
    throw Error(ErrorCode::kUsage, "times must be in [1, 1000], got " + std::to_string(times));
  }
  mt::Layer l = layer_from(layer, "layer", resolution);
  {
    py::gil_scoped_release release;
    for (int k = 0; k < times; ++k) l = mt::gaussian_blur(l, sigma);
  }
  return take_field(std::move(l));
}

py::array combine_py(const std::vector<py::object>& layers) {
  if (layers.empty()) throw Error(ErrorCode::kUsage, "combine needs at least one layer");
  std::vector<mt::Layer> fields;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    names.push_back("layer " + std::to_string(k));
    fields.push_back(layer_from(layers[k], names.back().c_str()));
  }
  mt::Layer out;
  {
    py::gil_scoped_release release;
    out = mt::product(fields, names);
  }
  return take_field(std::move(out));
}

py::array quantise_py(const py::handle& layer, double threshold) {
  return take_field(mt::binary_quantise(layer_from(layer, "layer"), threshold));
}

py::array white_noise_py(std::pair<int, int> shape, std::uint64_t seed, double low, double high) {
  const auto [ny, nx] = shape;
  if (nx < 1 || ny < 1) {
    throw Error(ErrorCode::kUsage, "shape: need at least one row and one column, got (" +
                                       std::to_string(ny) + ", " + std::to_string(nx) + ")");
  }
  check_grid_size(nx, ny, "shape");
  const GridGeometry g{nx, ny, 1.0, {}};
  return take_field(mt::white_noise(g, seed, low, high));
}

py::array terrain_py(const py::handle& z, double dx, std::optional<double> dy,
                     std::optional<double> resolution, double s0, double s_max, int levels) {
  require_positive(dx, "dx");
  if (dy) require_positive(*dy, "dy");
  if (resolution) require_positive(*resolution, "resolution");
  mt::ElevationGrid dem{layer_from(z, "z"), dx, dy.value_or(dx)};
  const mt::SlopeFitness params{s0, s_max, levels};
  FitnessMap p;
  {
    py::gil_scoped_release release;
    const Field<double> h = mt::resample_bilinear(dem, resolution.value_or(dx));
    p = mt::slope_to_fitness(mt::slope(h), params);
  }
  return take_field(std::move(p));
}

mt::RiskMeasure risk_measure(const std::string& name) {
  if (name == "inverse") return mt::RiskMeasure::kInverse;
  if (name == "complement") return mt::RiskMeasure::kComplement;
  throw Error(ErrorCode::kUsage, "measure: unknown '" + name + "' (inverse, complement)");
}

/// The risk levels with the map's placement, for path_share in world metres.
struct RiskLevelsPy {
  mt::RiskLevels levels;
  std::string measure;
};

RiskLevelsPy risk_levels_py(const py::handle& p, const std::vector<double>& fractions,
                            const std::string& measure, std::optional<double> resolution,
                            std::optional<Pair> origin) {
  const FitnessArg map(p, resolution, origin);
  const mt::RiskMeasure m = risk_measure(measure);
  return {mt::risk_levels(map.map(), fractions, m), measure};
}

void bind_risk(py::module_& m) {
  py::class_<RiskLevelsPy>(m, "RiskLevels",
                           "Cells whose risk (1/P, Sec. II; or 1 - P) is at least fractions of "
                           "the largest risk over the cells with P > 0 (Fig. 19).")
      .def_property_readonly(
          "level",
          [](py::object self) {
            return field_view(self.cast<RiskLevelsPy&>().levels.level, self, false);
          },
          "read-only (ny, nx) int32 view: how many thresholds each cell's risk reaches; P = 0 "
          "cells reach all")
      .def_property_readonly(
          "max_risk", [](const RiskLevelsPy& r) { return r.levels.max_risk; },
          "the largest risk over the cells with P > 0 (1/P or 1 - P, dimensionless)")
      .def_property_readonly(
          "fractions", [](const RiskLevelsPy& r) { return r.levels.fractions; }, "ascending")
      .def_property_readonly(
          "thresholds", [](const RiskLevelsPy& r) { return r.levels.thresholds; },
          "fractions x max_risk")
      .def_property_readonly(
          "area_share", [](const RiskLevelsPy& r) { return r.levels.area_share; },
          "share of the P > 0 cells at or above each threshold")
      .def_readonly("measure", &RiskLevelsPy::measure, "'inverse' (1/P) or 'complement' (1 - P)")
      .def(
          "shade", [](const RiskLevelsPy& r) { return take_field(mt::risk_shade(r.levels)); },
          "The levels as a grey (ny, nx) P-like array: 1 below every threshold, 0 at or above "
          "all, even greys between (the picture of `ghpf map risk --png`).")
      .def(
          "path_share",
          [](const RiskLevelsPy& r, const py::handle& path) {
            const std::vector<Vec2> points = points_from(path, "path");
            return mt::path_share(r.levels, points);
          },
          py::arg("path"),
          "Share of the length of an (N, 2) path in world metres that lies in cells at or "
          "above each threshold (segments split exactly at cell boundaries).");
  m.def("risk_levels", &risk_levels_py, py::arg("p"),
        py::arg("fractions") = std::vector<double>{0.85, 0.95}, py::kw_only(),
        py::arg("measure") = "inverse", py::arg("resolution") = py::none(),
        py::arg("origin") = py::none(),
        "Risk levels of P (a ghpf.Map or a 2D array placed by resolution, metres per cell, and "
        "origin, (x, y) metres), as `ghpf map risk --levels`: fractions in (0, 1], measure "
        "'inverse' (1/P, the paper's) or 'complement' (1 - P). Raises UsageError, "
        "InvalidMapError (no cell with P > 0).");
}

}  // namespace

void bind_maptools(py::module_& m) {
  m.def("occupancy_to_p", &occupancy_to_p, py::arg("occupancy"),
        "nav_msgs/OccupancyGrid values (a 2D array of integers -1..100, [row j, column i], row "
        "0 south) to a layer: P = 1 - occupancy/100, NaN where -1 (unknown). Raises "
        "InvalidMapError naming the first other value's cell. A new float64 array.");
  m.def("costmap_to_p", &costmap_to_p, py::arg("cost"),
        "nav2_costmap_2d costs (integers 0..255) to a layer: P = 1 - cost/253 up to 252, 0 for "
        "253 (inscribed) and 254 (lethal), NaN for 255 (no information); docs/maptools.md. "
        "Raises InvalidMapError for other values.");
  m.def("fill_unknown", &fill_unknown_py, py::arg("layer"), py::arg("unknown") = 0.5,
        "The layer as P: NaN (unknown) cells become `unknown` (in [0, 1]), then P is checked "
        "to lie in [0, 1] (InvalidMapError naming the cell).");
  m.def("blur", &blur_py, py::arg("layer"), py::arg("sigma"), py::kw_only(),
        py::arg("resolution") = 1.0, py::arg("times") = 1,
        "Gaussian blur of a layer, sigma metres (standard deviation), on cells of `resolution` "
        "metres, `times` times (aging: N blurs of sigma = one of sigma sqrt(N)), as `ghpf map "
        "blur`: the cell-integrated kernel truncated at 5 sigma, a mirrored edge (the sum of P "
        "is kept), NaN cells carry no weight. A new float64 array.");
  m.def("combine", &combine_py, py::arg("layers"),
        "The cell-wise product of a sequence of layers of one shape (independent causes of "
        "unfitness), as `ghpf map combine`; unknown (NaN) in any layer is unknown. Raises "
        "UsageError for shapes that differ.");
  m.def("quantise", &quantise_py, py::arg("layer"), py::arg("threshold") = 0.5,
        "Binary P (Fig. 8): P >= threshold -> 1, else 0; NaN stays NaN. threshold in (0, 1].");
  m.def("white_noise", &white_noise_py, py::arg("shape"), py::arg("seed"), py::arg("low") = 0.0,
        py::arg("high") = 1.0,
        "White-noise P (Sec. V.4, Fig. 17) of shape (ny, nx): independent uniforms on (low, "
        "high) from std::mt19937_64(seed), south row first; the same numbers as `ghpf map "
        "noise --seed` on every platform.");
  const mt::SlopeFitness sd;
  m.def("terrain_to_p", &terrain_py, py::arg("z"), py::kw_only(), py::arg("dx") = 1.0,
        py::arg("dy") = py::none(), py::arg("resolution") = py::none(), py::arg("s0") = sd.s0,
        py::arg("s_max") = sd.s_max, py::arg("levels") = sd.levels,
        "Elevation z (metres, [row j, column i], row 0 south, cells dx by dy metres; dy "
        "defaults to dx) to P for a ground vehicle, as `ghpf map terrain`: resampled "
        "bilinearly onto square cells of `resolution` metres (default dx), slope s = |grad z| "
        "by central differences, P = exp(-(s/s0)^2), P = 0 where s > s_max; levels N > 0 "
        "rounds P to multiples of 1/N. The output has floor(extent / resolution) cells a side.");
  bind_risk(m);
}

}  // namespace ghpf::python
