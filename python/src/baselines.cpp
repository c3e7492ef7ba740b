// SPDX-License-Identifier: Apache-2.0
// The baselines `ghpf compare` runs against GHPF: A*, D* Lite (incremental), fast marching
// (first and second order) with its geodesic. Same maps, points and metrics as ghpf.plan.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/dstar_lite.hpp"
#include "ghpf/baselines/fast_marching.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/plan/planner.hpp"
#include "maps.hpp"

namespace ghpf::python {
namespace {

namespace bl = ghpf::baselines;
using Pair = std::pair<double, double>;
using Clock = std::chrono::steady_clock;

/// A baseline's path: world points, the cells (grid planners), the planner's own cost.
struct BaselinePath {
  std::string planner;
  std::vector<Vec2> points;
  std::vector<CellIndex> cells;
  double cost = 0.0;
  std::size_t expanded = 0;
  PathMetrics metrics;
  double seconds = 0.0;
};

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

BaselinePath from_grid(const char* planner, const FitnessMap& p, bl::GridPath&& g, Vec2 start,
                       Vec2 goal, double seconds) {
  BaselinePath r;
  r.planner = planner;
  r.points = bl::world_path(p.geometry(), g.cells, start, goal);
  r.cells = std::move(g.cells);
  r.cost = g.cost;
  r.expanded = g.expanded;
  r.metrics = evaluate_path(p, r.points);
  r.seconds = seconds;
  return r;
}

BaselinePath astar_py(const py::handle& p, const py::handle& start, const py::handle& goal,
                      std::optional<double> resolution, std::optional<Pair> origin) {
  const FitnessArg map(p, resolution, origin);
  const GridGeometry& g = map.map().geometry();
  const Vec2 from = point_from(start, "start");
  const Vec2 to = point_from(goal, "goal");
  const CellIndex s = locate(g, from, "start");
  const CellIndex t = locate(g, to, "goal");
  py::gil_scoped_release release;
  const auto t0 = Clock::now();
  bl::GridPath path = bl::astar(map.map(), s, t);
  return from_grid("astar", map.map(), std::move(path), from, to, since(t0));
}

int checked_order(int order) {
  if (order != 1 && order != 2) {
    throw Error(ErrorCode::kUsage, "order must be 1 or 2, got " + std::to_string(order));
  }
  return order;
}

BaselinePath fmm_path_py(const py::handle& p, const py::handle& start, const py::handle& goal,
                         int order, std::optional<double> resolution, std::optional<Pair> origin) {
  const FitnessArg map(p, resolution, origin);
  checked_order(order);
  const Vec2 from = point_from(start, "start");
  const Vec2 to = point_from(goal, "goal");
  py::gil_scoped_release release;
  const auto t0 = Clock::now();
  bl::FastMarchingPath f = bl::fast_marching_path(map.map(), from, to, order);
  BaselinePath r;
  r.planner = order == 1 ? "fmm1" : "fmm2";
  r.points = std::move(f.points);
  r.cost = f.travel_time;
  r.expanded = f.accepted;
  r.seconds = since(t0);
  r.metrics = evaluate_path(map.map(), r.points);
  return r;
}

/// T with the map it was marched on, so that geodesics can be traced later.
struct TravelTimesPy {
  FitnessMap p;
  bl::TravelTimes times;
};

TravelTimesPy fmm_py(const py::handle& p, const py::handle& goal, int order, double exact_radius,
                     std::optional<std::pair<int, int>> stop_at, std::optional<double> resolution,
                     std::optional<Pair> origin) {
  const FitnessArg map(p, resolution, origin);
  bl::FastMarchingOptions options;
  options.order = checked_order(order);
  if (!(exact_radius >= 0.0) || !std::isfinite(exact_radius)) {
    throw Error(ErrorCode::kUsage, "exact_radius must be a number >= 0 (metres)");
  }
  options.exact_radius = exact_radius;
  if (stop_at) {
    const CellIndex c{stop_at->first, stop_at->second};
    if (!map.map().geometry().contains(c)) {
      throw Error(ErrorCode::kUsage, "stop_at (" + std::to_string(c.i) + ", " +
                                         std::to_string(c.j) + ") is outside the map");
    }
    options.stop_at = c;
  }
  const Vec2 to = point_from(goal, "goal");
  TravelTimesPy out{map.map(), {}};
  py::gil_scoped_release release;
  out.times = bl::fast_marching(out.p, to, options);
  return out;
}

py::array flags_view(const std::vector<std::uint8_t>& flags, const GridGeometry& g,
                     py::handle owner) {
  const auto nx = static_cast<py::ssize_t>(g.nx);
  const auto ny = static_cast<py::ssize_t>(g.ny);
  py::array a(py::dtype::of<bool>(), {ny, nx}, {nx, py::ssize_t{1}},
              reinterpret_cast<const bool*>(flags.data()), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

/// D* Lite with the world points of its current start and goal (for the world path).
class DStarLitePy {
 public:
  DStarLitePy(const py::handle& p, const py::handle& start, const py::handle& goal,
              std::optional<double> resolution, std::optional<Pair> origin)
      : DStarLitePy(FitnessArg(p, resolution, origin), point_from(start, "start"),
                    point_from(goal, "goal")) {}

  BaselinePath plan() {
    py::gil_scoped_release release;
    const auto t0 = Clock::now();
    bl::GridPath path = dstar_.plan();
    return from_grid("dstar_lite", dstar_.fitness(), std::move(path), start_, goal_, since(t0));
  }

  void update_cells(const py::handle& cells, const py::handle& fitness) {
    const auto c = py::array::ensure(cells);
    if (!c || c.ndim() != 2 || c.shape(1) != 2 ||
        (c.dtype().kind() != 'i' && c.dtype().kind() != 'u')) {
      throw Error(ErrorCode::kUsage, "cells must be a (K, 2) array of integer (i, j) cell indices");
    }
    const auto ij = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(c);
    const auto k = static_cast<std::size_t>(ij.shape(0));
    const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
        py::module_::import("numpy").attr("broadcast_to")(fitness, py::make_tuple(k)));
    std::vector<bl::CellChange> changes(k);
    for (std::size_t n = 0; n < k; ++n) {
      const long long i = ij.at(n, 0);
      const long long j = ij.at(n, 1);
      // Beyond int the cell is outside any map; say so with the index as given.
      if (i < INT32_MIN || i > INT32_MAX || j < INT32_MIN || j > INT32_MAX) {
        throw Error(ErrorCode::kInvalidProblem, "cell (" + std::to_string(i) + ", " +
                                                    std::to_string(j) + ") is outside the map");
      }
      changes[n] = {{static_cast<int>(i), static_cast<int>(j)}, values.at(n)};
    }
    dstar_.update_cells(changes);
  }

  void move_start(const py::handle& start) {
    const Vec2 point = point_from(start, "start");
    dstar_.move_start(locate(dstar_.fitness().geometry(), point, "start"));
    start_ = point;
  }

  const bl::DStarLite& dstar() const { return dstar_; }
  Vec2 start() const { return start_; }
  Vec2 goal() const { return goal_; }

 private:
  DStarLitePy(const FitnessArg& map, Vec2 start, Vec2 goal)
      : dstar_(map.map(), locate(map.map().geometry(), start, "start"),
               locate(map.map().geometry(), goal, "goal")),
        start_(start),
        goal_(goal) {}

  bl::DStarLite dstar_;
  Vec2 start_;
  Vec2 goal_;
};

py::tuple pair_of(Vec2 v) {
  return py::make_tuple(v.x, v.y);
}
py::tuple pair_of(CellIndex c) {
  return py::make_tuple(c.i, c.j);
}

void bind_path_class(py::module_& m) {
  py::class_<BaselinePath>(m, "BaselinePath",
                           "A baseline planner's path, scored by evaluate_path as GHPF's is.")
      .def_readonly("planner", &BaselinePath::planner,
                    "'astar', 'dstar_lite', 'fmm1' or 'fmm2' (the names of `ghpf compare`)")
      .def_property_readonly(
          "path",
          [](py::object self) { return points_view(self.cast<BaselinePath&>().points, self); },
          "read-only (N, 2) float64 array of (x, y) world metres, start point to goal point (no "
          "copy); for A* and D* Lite the start, the centres of the path's cells, the goal")
      .def_property_readonly(
          "cells",
          [](py::object self) { return cells_view(self.cast<BaselinePath&>().cells, self); },
          "read-only (M, 2) int32 array of the (i, j) cells of a grid path, start cell to goal "
          "cell; empty for fast marching")
      .def_readonly("cost", &BaselinePath::cost,
                    "the planner's own cost, metres of risk (eq. 5): the cell graph's cost for "
                    "A* and D* Lite (on a binary map the MovingAI octile length times the "
                    "resolution), T at the start cell centre for fast marching")
      .def_readonly("expanded", &BaselinePath::expanded,
                    "cells expanded (A*, D* Lite: this plan() call only) or accepted (fast "
                    "marching)")
      .def_readonly("metrics", &BaselinePath::metrics, "evaluate_path of path on the map")
      .def_readonly("seconds", &BaselinePath::seconds, "the planner's own work, seconds")
      .def("__repr__", [](const BaselinePath& r) {
        std::ostringstream o;
        o << "<ghpf.BaselinePath " << r.planner << " " << r.metrics.length << " m, risk "
          << r.metrics.risk << " m, cost " << r.cost << " m, " << r.points.size() << " points>";
        return o.str();
      });
}

void bind_travel_times(py::module_& m) {
  py::class_<TravelTimesPy>(m, "TravelTimes",
                            "Fast marching's T: the least risk (eq. 5) from each cell centre to "
                            "the goal point, the solution of |grad T| = 1/P.")
      .def_property_readonly(
          "t",
          [](py::object self) {
            return field_view(self.cast<TravelTimesPy&>().times.t, self, false);
          },
          "read-only (ny, nx) float64 array of T at the cell centres, metres of risk (no copy); "
          "inf where not reached or P = 0")
      .def_property_readonly(
          "known",
          [](py::object self) {
            auto& tt = self.cast<TravelTimesPy&>();
            return flags_view(tt.times.known, tt.p.geometry(), self);
          },
          "read-only (ny, nx) bool array: where T is final (all reached cells unless stop_at)")
      .def_property_readonly(
          "goal_cell", [](const TravelTimesPy& t) { return pair_of(t.times.goal); }, "(i, j)")
      .def_property_readonly(
          "goal", [](const TravelTimesPy& t) { return pair_of(t.times.goal_point); },
          "(x, y) world metres")
      .def_property_readonly(
          "accepted", [](const TravelTimesPy& t) { return t.times.accepted; }, "cells accepted")
      .def(
          "geodesic",
          [](const TravelTimesPy& t, const py::handle& start) {
            const Vec2 from = point_from(start, "start");
            std::vector<Vec2> points;
            {
              py::gil_scoped_release release;
              points = bl::geodesic(t.p, t.times, from);
            }
            py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
            for (std::size_t k = 0; k < points.size(); ++k) {
              out.mutable_at(k, 0) = points[k].x;
              out.mutable_at(k, 1) = points[k].y;
            }
            return out;
          },
          py::arg("start"),
          "The geodesic from start ((x, y) metres) down T to the goal point: an (N, 2) array of "
          "world metres crossing only cells with P > 0. Raises NoPathError where T is inf.");
}

void bind_dstar(py::module_& m) {
  py::class_<DStarLitePy>(m, "DStarLite",
                          "D* Lite (Koenig & Likhachev 2002): A*'s graph and costs, searched "
                          "backwards from the goal and repaired incrementally after cells "
                          "change or the start moves.")
      .def(py::init<const py::handle&, const py::handle&, const py::handle&, std::optional<double>,
                    std::optional<Pair>>(),
           py::arg("p"), py::arg("start"), py::arg("goal"), py::kw_only(),
           py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
           "Copies P (a ghpf.Map or a 2D array placed by resolution and origin); start and goal "
           "are (x, y) world metres. Raises InvalidMapError, InvalidProblemError.")
      .def("plan", &DStarLitePy::plan,
           "Computes (first call) or repairs the cheapest path from the current start; returns a "
           "BaselinePath ('dstar_lite'), .expanded counting this call only. Raises NoPathError, "
           "InvalidProblemError (the start became forbidden).")
      .def("update_cells", &DStarLitePy::update_cells, py::arg("cells"), py::arg("fitness"),
           "Sets P of cells, a (K, 2) integer array of (i, j) (column, row from the south edge), "
           "to fitness (a number or K numbers in [0, 1]; 0 = forbidden). The next plan() "
           "repairs the path. Raises InvalidMapError, InvalidProblemError (cell outside).")
      .def("move_start", &DStarLitePy::move_start, py::arg("start"),
           "The robot moved to start ((x, y) world metres): the next plan() starts there.")
      .def_property_readonly(
          "p",
          [](py::object self) {
            auto& d = self.cast<DStarLitePy&>();
            return field_view(const_cast<FitnessMap&>(d.dstar().fitness()), self, false);
          },
          "its current P, a read-only (ny, nx) view (no copy)")
      .def_property_readonly(
          "start", [](const DStarLitePy& d) { return pair_of(d.start()); }, "(x, y) metres")
      .def_property_readonly(
          "goal", [](const DStarLitePy& d) { return pair_of(d.goal()); }, "(x, y) metres")
      .def_property_readonly(
          "start_cell", [](const DStarLitePy& d) { return pair_of(d.dstar().start()); }, "(i, j)")
      .def_property_readonly(
          "goal_cell", [](const DStarLitePy& d) { return pair_of(d.dstar().goal()); }, "(i, j)");
}

}  // namespace

void bind_baselines(py::module_& m) {
  bind_path_class(m);
  bind_travel_times(m);
  bind_dstar(m);
  m.def("astar", &astar_py, py::arg("p"), py::arg("start"), py::arg("goal"), py::kw_only(),
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        R"(A* on the 8-connected cell graph, as `ghpf compare` runs it: the cheapest cell path,
edge cost = length (metres) x mean 1/P of its two cells (the risk of eq. 5 along the edge), no
corner cutting; on a binary map the MovingAI octile optimum. Returns a BaselinePath ('astar').

p: a ghpf.Map or a 2D array placed by resolution (metres per cell) and origin ((x, y) metres).
start, goal: (x, y) world metres; the path runs from the start point through the cell centres
to the goal point. Raises InvalidProblemError (bad endpoints), NoPathError.)");
  m.def("fast_marching_path", &fmm_path_py, py::arg("p"), py::arg("start"), py::arg("goal"),
        py::kw_only(), py::arg("order") = 2, py::arg("resolution") = py::none(),
        py::arg("origin") = py::none(),
        R"(Fast marching for |grad T| = 1/P from the goal point until the start cell is final,
then the geodesic down T: the least-risk continuous path (eq. 5). Returns a BaselinePath
('fmm1' or 'fmm2'; .cost = T at the start cell centre, metres).

order: 1 (first-order upwind) or 2 (second order where two upwind values exist).
start, goal: (x, y) world metres. Raises InvalidProblemError, NoPathError.)");
  m.def("fast_marching", &fmm_py, py::arg("p"), py::arg("goal"), py::kw_only(),
        py::arg("order") = 2, py::arg("exact_radius") = bl::FastMarchingOptions{}.exact_radius,
        py::arg("stop_at") = py::none(), py::arg("resolution") = py::none(),
        py::arg("origin") = py::none(),
        R"(T, the least risk from every cell centre to the goal point ((x, y) metres): Sethian's
fast marching for |grad T| = 1/P with P cell-wise constant, cells 4-connected, P = 0 excluded.
Returns a TravelTimes (T in metres; .geodesic(start) traces a path).

order: 1 or 2. exact_radius: metres; cells this close to the goal (and its 8 neighbours) start
with the straight segment's risk (the point source is singular). stop_at: a cell (i, j) at
whose acceptance marching stops. Raises InvalidProblemError (goal outside or forbidden).)");
}

}  // namespace ghpf::python
