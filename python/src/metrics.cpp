// SPDX-License-Identifier: Apache-2.0
// ghpf.PathMetrics and evaluate_path: the scores every planner's path gets (eq. 5).
#include <pybind11/stl.h>

#include <sstream>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "maps.hpp"

namespace ghpf::python {

void bind_metrics(py::module_& m) {
  using Pair = std::pair<double, double>;
  py::class_<PathMetrics>(m, "PathMetrics", "Scores of a path against a map (docs/conventions.md).")
      .def_readonly("length", &PathMetrics::length, "metres")
      .def_readonly("risk", &PathMetrics::risk,
                    "integral of 1/P ds along the path (eq. 5), metres; inf if it crosses P = 0")
      .def_readonly("min_fitness", &PathMetrics::min_fitness, "smallest P of any cell crossed")
      .def_readonly("total_turning", &PathMetrics::total_turning,
                    "sum of |heading change| at the vertices, radians")
      .def_readonly("max_curvature", &PathMetrics::max_curvature,
                    "largest turning angle / mean adjacent segment length, 1/m")
      .def_readonly("points", &PathMetrics::points, "number of points")
      .def("as_dict",
           [](const PathMetrics& s) {
             py::dict d;
             d["length"] = s.length;
             d["risk"] = s.risk;
             d["min_fitness"] = s.min_fitness;
             d["total_turning"] = s.total_turning;
             d["max_curvature"] = s.max_curvature;
             d["points"] = s.points;
             return d;
           })
      .def("__repr__", [](const PathMetrics& s) {
        std::ostringstream o;
        o << "<ghpf.PathMetrics length " << s.length << " m, risk " << s.risk << " m, min P "
          << s.min_fitness << ", " << s.points << " points>";
        return o.str();
      });
  m.def(
      "evaluate_path",
      [](const py::handle& p, const py::handle& path, std::optional<double> resolution,
         std::optional<Pair> origin) {
        const FitnessArg map(p, resolution, origin);
        const std::vector<Vec2> points = points_from(path, "path");
        return evaluate_path(map.map(), points);
      },
      py::arg("p"), py::arg("path"), py::kw_only(), py::arg("resolution") = py::none(),
      py::arg("origin") = py::none(),
      "Scores an (N, 2) polyline in world metres against P (a ghpf.Map, or a 2D array placed "
      "by resolution and origin). P is constant per cell, so the risk integral is exact; points "
      "outside the map count as P = 0.");
}

}  // namespace ghpf::python
