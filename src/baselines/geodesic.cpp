// SPDX-License-Identifier: Apache-2.0
// Backtracking the geodesic of a fast-marching solution: dx/ds = -grad T / |grad T|.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "baselines/unreached.hpp"
#include "ghpf/baselines/fast_marching.hpp"
#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"

namespace ghpf::baselines {

namespace {

constexpr double kStepCells = 0.25;  // arc-length step of the continuous descent
constexpr double kStallCells = 6.0;  // arc length without reaching a lower cell = a stall

class Backtracker {
 public:
  Backtracker(const FitnessMap& p, const TravelTimes& times)
      : p_(p), g_(p.geometry()), times_(times) {}

  std::vector<Vec2> run(Vec2 start_world) {
    x_ = g_.world_to_grid(start_world);
    const std::optional<CellIndex> c0 = g_.cell_at_grid(x_);
    if (!c0 || !known(*c0)) throw_no_path("fast marching", c0.value_or(CellIndex{}), times_.goal);
    out_.push_back(start_world);
    best_ = t_of(*c0);
    const long max_steps =
        static_cast<long>(8.0 * (g_.nx + g_.ny) / kStepCells + 4.0 * times_.accepted) + 1000;
    long steps = 0;
    double since_progress = 0.0;
    while (!try_finish()) {
      if (++steps > max_steps) {
        descend_cells(/*to_goal=*/true);
        try_finish();
        break;
      }
      if (continuous_step()) {
        const double t = t_of(*g_.cell_at_grid(x_));
        if (t < best_) {
          best_ = t;
          since_progress = 0.0;
        } else {
          since_progress += kStepCells;
        }
        if (since_progress <= kStallCells) continue;
      }
      descend_cells(/*to_goal=*/false);
      since_progress = 0.0;
    }
    return out_;
  }

 private:
  bool known(CellIndex c) const { return g_.contains(c) && times_.known[g_.index(c)] != 0; }
  double t_of(CellIndex c) const { return times_.t[c]; }

  // Upwind gradient at a cell centre, per metre: along each axis the one-sided difference to
  // the lower known neighbour, 0 if neither is lower. (Central differences, tried too, follow
  // white-noise maps worse: 5-15 % more risk on 48 x 36 maps.)
  Vec2 cell_gradient(CellIndex c) const {
    const double t = t_of(c);
    const double h = g_.resolution;
    Vec2 grad{};
    for (const int axis : {0, 1}) {
      double best = t;
      double slope = 0.0;
      for (const int s : {-1, 1}) {
        const CellIndex n = axis == 0 ? CellIndex{c.i + s, c.j} : CellIndex{c.i, c.j + s};
        if (!known(n) || t_of(n) >= best) continue;
        best = t_of(n);
        slope = s * (t_of(n) - t) / h;
      }
      (axis == 0 ? grad.x : grad.y) = slope;
    }
    return grad;
  }

  // Bilinear blend of the cell-centre gradients around grid point x, over known cells only.
  Vec2 gradient(Vec2 x) const {
    const double fx = x.x - 0.5;
    const double fy = x.y - 0.5;
    const int i0 = static_cast<int>(std::floor(fx));
    const int j0 = static_cast<int>(std::floor(fy));
    const double wx = fx - i0;
    const double wy = fy - j0;
    Vec2 sum{};
    double weight = 0.0;
    for (const int dj : {0, 1}) {
      for (const int di : {0, 1}) {
        const CellIndex c{i0 + di, j0 + dj};
        if (!known(c)) continue;
        const double w = (di ? wx : 1.0 - wx) * (dj ? wy : 1.0 - wy);
        sum = sum + w * cell_gradient(c);
        weight += w;
      }
    }
    if (weight > 1e-12) return (1.0 / weight) * sum;
    const std::optional<CellIndex> c = g_.cell_at_grid(x);
    return c && known(*c) ? cell_gradient(*c) : Vec2{};
  }

  static std::optional<Vec2> descent(Vec2 grad) {
    const double n = norm(grad);
    if (!(n > 0.0) || !std::isfinite(n)) return std::nullopt;
    return (-1.0 / n) * grad;
  }

  // A segment is clear if the exact risk integral along it is finite (no P = 0 cell crossed,
  // with the evaluator's own rule for points on cell edges) and it ends in a known cell.
  bool clear(Vec2 a, Vec2 b) const {
    const std::optional<CellIndex> cb = g_.cell_at_grid(b);
    if (!cb || !known(*cb)) return false;
    const std::array<Vec2, 2> seg{g_.grid_to_world(a), g_.grid_to_world(b)};
    return std::isfinite(evaluate_path(p_, seg).risk);
  }

  void go(Vec2 x) {
    x_ = x;
    out_.push_back(g_.grid_to_world(x));
  }

  // One midpoint (RK2) step; false if no clear step exists.
  bool continuous_step() {
    const std::optional<Vec2> d1 = descent(gradient(x_));
    if (!d1) return false;
    const std::optional<Vec2> d2 = descent(gradient(x_ + (0.5 * kStepCells) * *d1));
    const Vec2 next = x_ + kStepCells * d2.value_or(*d1);
    if (clear(x_, next)) {
      go(next);
      return true;
    }
    // At a corner the blended gradient can point into the wall: slide along the stronger axis.
    const Vec2 d = d2.value_or(*d1);
    const Vec2 slides[2] = {{std::copysign(kStepCells, d.x), 0.0},
                            {0.0, std::copysign(kStepCells, d.y)}};
    const int first = std::abs(d.x) >= std::abs(d.y) ? 0 : 1;
    for (const int k : {first, 1 - first}) {
      const Vec2 next_slide = x_ + slides[k];
      const double along = k == 0 ? d.x : d.y;
      if (std::abs(along) > 1e-3 && clear(x_, next_slide)) {
        go(next_slide);
        return true;
      }
    }
    return false;
  }

  // Cell to cell: to the centre of the current cell, then to the lowest-T neighbour (8 moves, no
  // corner cutting) until below every T seen so far (or, with to_goal, the goal cell). Every
  // non-seed known cell has a lower 4-neighbour (the one that fixed its value), so T strictly
  // decreases and this ends.
  void descend_cells(bool to_goal) {
    CellIndex c = *g_.cell_at_grid(x_);
    const Vec2 centre{c.i + 0.5, c.j + 0.5};
    if (!(x_ == centre)) go(centre);
    while (!(c == times_.goal) && (to_goal || t_of(c) >= best_)) {
      if (finish_in_disc(c)) return;
      std::optional<CellIndex> next;
      for (const Move& m : moves()) {
        const CellIndex n{c.i + m.di, c.j + m.dj};
        if (!known(n) || !move_allowed(p_, c, m)) continue;
        if (t_of(n) < (next ? t_of(*next) : t_of(c))) next = n;
      }
      if (!next) {
        throw Error(ErrorCode::kInternal, "geodesic: no lower neighbour of cell (" +
                                              std::to_string(c.i) + ", " + std::to_string(c.j) +
                                              ")");
      }
      c = *next;
      go({c.i + 0.5, c.j + 0.5});
    }
    best_ = std::min(best_, t_of(c));
  }

  // In a seeded cell T is the straight segment's risk: go straight if nothing is in the way.
  bool finish_in_disc(CellIndex c) {
    if (!times_.seeded[g_.index(c)]) return false;
    const Vec2 goal = g_.world_to_grid(times_.goal_point);
    if (!clear(x_, goal)) return false;
    go(goal);
    done_ = true;
    return true;
  }

  bool try_finish() {
    if (done_) return true;
    const std::optional<CellIndex> c = g_.cell_at_grid(x_);
    const Vec2 goal = g_.world_to_grid(times_.goal_point);
    if (c && (*c == times_.goal || finish_in_disc(*c))) {
      if (!done_ && !(x_ == goal)) go(goal);  // inside the goal cell: a straight, clear segment
      done_ = true;
    }
    return done_;
  }

  const FitnessMap& p_;
  const GridGeometry& g_;
  const TravelTimes& times_;
  Vec2 x_{};  // grid coordinates
  double best_ = kInf;
  bool done_ = false;
  std::vector<Vec2> out_;
};

}  // namespace

std::vector<Vec2> geodesic(const FitnessMap& p, const TravelTimes& times, Vec2 start) {
  return Backtracker(p, times).run(start);
}

}  // namespace ghpf::baselines
