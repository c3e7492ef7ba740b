// SPDX-License-Identifier: Apache-2.0
// Sethian's fast marching (Level Set Methods and Fast Marching Methods, 1999, ch. 8) on cell
// centres; the second-order variant uses the one-sided difference (3T - 4T1 + T2) / 2h where
// two upwind values are known and monotone.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <queue>
#include <string>
#include <utility>

#include "baselines/unreached.hpp"
#include "ghpf/baselines/fast_marching.hpp"
#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::baselines {

namespace {

enum : std::uint8_t { kFar = 0, kTrial = 1, kKnown = 2 };

// The upwind term of one axis: a (T - b)^2, with `upwind` the nearer known value T1.
struct AxisTerm {
  double a = 0.0;
  double b = 0.0;
  double upwind = kInf;
};

class Marcher {
 public:
  Marcher(const FitnessMap& p, int order, TravelTimes& out)
      : p_(p), g_(p.geometry()), order_(order), out_(out) {}

  // The smaller known neighbour along one axis, and a second-order term if the cell beyond it
  // is known with a value no larger (the monotone case where the wider stencil is upwind).
  AxisTerm axis_term(CellIndex c, int di, int dj, bool second_order) const {
    AxisTerm best;
    const double h = g_.resolution;
    for (const int s : {-1, 1}) {
      const CellIndex n1{c.i + s * di, c.j + s * dj};
      if (!known(n1)) continue;
      const double t1 = out_.t[n1];
      if (t1 >= best.upwind) continue;
      best = {1.0 / (h * h), t1, t1};
      const CellIndex n2{c.i + 2 * s * di, c.j + 2 * s * dj};
      if (second_order && known(n2) && out_.t[n2] <= t1) {
        best.a = 9.0 / (4.0 * h * h);
        best.b = (4.0 * t1 - out_.t[n2]) / 3.0;
      }
    }
    return best;
  }

  // Solves sum_k a_k (T - b_k)^2 = 1/P^2 over the axes that have an upwind value.
  double update(CellIndex c) const {
    const double f = 1.0 / p_[c];
    for (const bool second : {order_ == 2, false}) {
      const AxisTerm x = axis_term(c, 1, 0, second);
      const AxisTerm y = axis_term(c, 0, 1, second);
      const bool hx = std::isfinite(x.upwind);
      const bool hy = std::isfinite(y.upwind);
      if (!hx && !hy) return kInf;
      if (hx && hy) {
        const double qa = x.a + y.a;
        const double qb = -2.0 * (x.a * x.b + y.a * y.b);
        const double qc = x.a * x.b * x.b + y.a * y.b * y.b - f * f;
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
          const double t = (-qb + std::sqrt(disc)) / (2.0 * qa);
          if (t >= std::max(x.upwind, y.upwind)) return t;
        }
        if (second) continue;  // the wide stencil failed here: retry at first order
      }
      // One axis alone: the front arrives along it.
      double t = kInf;
      if (hx) t = std::min(t, x.b + f / std::sqrt(x.a));
      if (hy) t = std::min(t, y.b + f / std::sqrt(y.a));
      return t;
    }
    return kInf;
  }

  bool known(CellIndex c) const { return g_.contains(c) && out_.known[g_.index(c)] != 0; }

  void run(const std::vector<CellIndex>& seeds, const std::optional<CellIndex>& stop_at) {
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> trial;
    std::vector<std::uint8_t> state(g_.cell_count(), kFar);
    for (const CellIndex c : seeds) {
      state[g_.index(c)] = kKnown;
      out_.known[g_.index(c)] = 1;
      ++out_.accepted;
    }
    const auto relax_neighbours = [&](CellIndex c) {
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const CellIndex n{c.i + di, c.j + dj};
        if (!passable(p_, n)) continue;
        const std::size_t k = g_.index(n);
        if (state[k] == kKnown) continue;
        const double t = update(n);
        if (t < out_.t[n]) {
          out_.t[n] = t;
          state[k] = kTrial;
          trial.push({t, k});
        }
      }
    };
    for (const CellIndex c : seeds) relax_neighbours(c);
    if (stop_at && known(*stop_at)) return;
    while (!trial.empty()) {
      const auto [t, k] = trial.top();
      trial.pop();
      if (state[k] != kTrial || t != out_.t.storage()[k]) continue;  // stale entry
      state[k] = kKnown;
      out_.known[k] = 1;
      ++out_.accepted;
      const CellIndex c = g_.cell_of_index(k);
      if (stop_at && c == *stop_at) return;
      relax_neighbours(c);
    }
  }

 private:
  const FitnessMap& p_;
  const GridGeometry& g_;
  int order_;
  TravelTimes& out_;
};

}  // namespace

TravelTimes fast_marching(const FitnessMap& p, Vec2 goal, const FastMarchingOptions& options) {
  validate_fitness(p);
  if (options.order != 1 && options.order != 2) {
    throw Error(ErrorCode::kUsage,
                "fast marching: order must be 1 or 2, got " + std::to_string(options.order));
  }
  const GridGeometry& g = p.geometry();
  const CellIndex goal_cell = locate(g, goal, "goal");
  if (!passable(p, goal_cell)) {
    throw Error(ErrorCode::kInvalidProblem, "goal cell (" + std::to_string(goal_cell.i) + ", " +
                                                std::to_string(goal_cell.j) +
                                                ") is forbidden (P = 0)");
  }
  TravelTimes out;
  out.t = Field<double>(g, kInf);
  out.known.assign(g.cell_count(), 0);
  out.goal = goal_cell;
  out.goal_point = goal;
  out.exact_radius = options.exact_radius;
  // The point source: the straight segment's exact risk (eq. 5) in the 3 x 3 block around the
  // goal and within the exact radius, where it is not blocked.
  out.seeded.assign(g.cell_count(), 0);
  std::vector<CellIndex> seeds;
  const double block = std::numbers::sqrt2 * g.resolution;
  const double radius = std::max(options.exact_radius, block);
  const int reach = static_cast<int>(std::ceil(radius / g.resolution)) + 1;
  for (int j = goal_cell.j - reach; j <= goal_cell.j + reach; ++j) {
    for (int i = goal_cell.i - reach; i <= goal_cell.i + reach; ++i) {
      const CellIndex c{i, j};
      if (!passable(p, c)) continue;
      const bool near = std::abs(i - goal_cell.i) <= 1 && std::abs(j - goal_cell.j) <= 1;
      if (!near && norm(g.cell_center(c) - goal) > options.exact_radius) continue;
      const std::array<Vec2, 2> segment{goal, g.cell_center(c)};
      const double risk = evaluate_path(p, segment).risk;
      if (!std::isfinite(risk)) continue;
      out.t[c] = risk;
      out.seeded[g.index(c)] = 1;
      seeds.push_back(c);
    }
  }
  Marcher(p, options.order, out).run(seeds, options.stop_at);
  return out;
}

FastMarchingPath fast_marching_path(const FitnessMap& p, Vec2 start, Vec2 goal, int order) {
  const GridGeometry& g = p.geometry();
  const CellIndex start_cell = locate(g, start, "start");
  const CellIndex goal_cell = locate(g, goal, "goal");
  check_problem(p, start_cell, goal_cell);
  FastMarchingOptions options;
  options.order = order;
  options.stop_at = start_cell;
  const TravelTimes times = fast_marching(p, goal, options);
  if (!times.known[g.index(start_cell)]) throw_no_path("fast marching", start_cell, goal_cell);
  FastMarchingPath out;
  out.travel_time = times.t[start_cell];
  out.accepted = times.accepted;
  out.points = geodesic(p, times, start);
  return out;
}

}  // namespace ghpf::baselines
