// SPDX-License-Identifier: Apache-2.0
#include "ghpf/path.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "descent_tree.hpp"
#include "ghpf/error.hpp"

namespace ghpf {

namespace {

// Below this |u| (V per cell) the direction of u is rounding noise.
constexpr double kFlat = 1e-13;

class Tracer {
 public:
  Tracer(const Potential& potential, const PolicyField& policy, const TraceOptions& options)
      : potential_(potential), policy_(policy), options_(options), g_(potential.v.geometry()) {}

  TracedPath run(Vec2 start_world, Vec2 goal_world) {
    pos_ = g_.world_to_grid(start_world);
    goal_ = g_.world_to_grid(goal_world);
    const std::optional<CellIndex> c0 = cell_of(pos_);
    if (!c0 || !is_admissible(potential_.state[*c0])) {
      throw Error(ErrorCode::kInvalidProblem, "path start is not in an admissible cell");
    }
    out_.points.push_back(start_world);
    best_ = v_of(*c0);
    // Each continuous phase ends by reaching the goal or by a stall; a stall is followed by a
    // descent-tree walk that ends strictly below every V seen so far, so phases cannot repeat
    // and the loop ends. The step cap is a second guard: past it, only the tree is followed.
    const double budget_cells =
        8.0 * (g_.nx + g_.ny) + 4.0 * static_cast<double>(potential_.unknowns);
    const long max_steps = static_cast<long>(budget_cells / options_.step_cells) + 1000;
    double since_progress = 0.0;
    while (!near_goal()) {
      if (out_.rk4_steps > max_steps) {
        walk_tree(/*to_goal=*/true);
        break;
      }
      const std::optional<double> h = continuous_step();
      if (h) {
        const double v = v_of(*cell_of(pos_));
        if (v < best_) {
          best_ = v;
          since_progress = 0.0;
        } else {
          since_progress += *h;
        }
        if (since_progress <= options_.stall_cells) continue;
      }
      since_progress = 0.0;
      walk_tree(/*to_goal=*/false);
    }
    finish(goal_world);
    return std::move(out_);
  }

 private:
  std::optional<CellIndex> cell_of(Vec2 g) const {
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x <= g_.nx && g.y <= g_.ny)) return std::nullopt;
    return CellIndex{std::min(static_cast<int>(g.x), g_.nx - 1),
                     std::min(static_cast<int>(g.y), g_.ny - 1)};
  }
  double v_of(CellIndex c) const { return potential_.v[c]; }
  bool admissible(int i, int j) const {
    return g_.contains({i, j}) && is_admissible(potential_.state(i, j));
  }
  bool near_goal() const {
    const std::optional<CellIndex> c = cell_of(pos_);
    return (c && *c == potential_.goal) || norm(pos_ - goal_) <= options_.goal_radius_cells;
  }

  // Every cell that the segment's bounding box touches is admissible: conservative, so a step
  // never clips the corner of a forbidden cell.
  bool segment_clear(Vec2 a, Vec2 b) const {
    const std::optional<CellIndex> ca = cell_of(a);
    const std::optional<CellIndex> cb = cell_of(b);
    if (!ca || !cb) return false;
    for (int j = std::min(ca->j, cb->j); j <= std::max(ca->j, cb->j); ++j) {
      for (int i = std::min(ca->i, cb->i); i <= std::max(ca->i, cb->i); ++i) {
        if (!admissible(i, j)) return false;
      }
    }
    return true;
  }

  std::optional<Vec2> direction(Vec2 p) const {
    const Vec2 u = policy_.at_grid(p);
    const double m = norm(u);
    if (!(m > kFlat)) return std::nullopt;
    return (1.0 / m) * u;
  }

  // One RK4 step of dx/ds = u/|u| (arc length, eq. 7 normalised), halving the step until the
  // segment is clear. Returns the step length taken, or nullopt on a stall.
  std::optional<double> continuous_step() {
    for (double h = options_.step_cells; h >= options_.min_step_cells; h *= 0.5) {
      const std::optional<Vec2> k1 = direction(pos_);
      if (!k1) return std::nullopt;
      const std::optional<Vec2> k2 = direction(pos_ + (0.5 * h) * *k1);
      if (!k2) continue;
      const std::optional<Vec2> k3 = direction(pos_ + (0.5 * h) * *k2);
      if (!k3) continue;
      const std::optional<Vec2> k4 = direction(pos_ + h * *k3);
      if (!k4) continue;
      const Vec2 q = pos_ + (h / 6.0) * (*k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
      if (!segment_clear(pos_, q)) continue;
      pos_ = q;
      out_.points.push_back(g_.grid_to_world(q));
      ++out_.rk4_steps;
      return h;
    }
    return std::nullopt;
  }

  // Follows the descent tree cell by cell until a cell strictly below every V seen so far (or
  // the goal). Moves between 8-neighbours whose side cells are admissible stay inside admissible
  // cells, from any point of the first cell.
  void walk_tree(bool to_goal) {
    if (tree_.empty()) tree_ = detail::build_descent_tree(potential_);
    std::size_t c = g_.index(*cell_of(pos_));
    const std::size_t goal = g_.index(potential_.goal);
    while (c != goal) {
      const std::int64_t p = tree_[c];
      if (p < 0)
        throw Error(ErrorCode::kInternal, "descent tree does not cover an admissible cell");
      c = static_cast<std::size_t>(p);
      const CellIndex cell = g_.cell_of_index(c);
      pos_ = {cell.i + 0.5, cell.j + 0.5};
      out_.points.push_back(g_.cell_center(cell));
      ++out_.fallback_steps;
      if (!to_goal && v_of(cell) < best_) {
        best_ = v_of(cell);
        return;
      }
    }
  }

  void finish(Vec2 goal_world) {
    if (!segment_clear(pos_, goal_)) walk_tree(/*to_goal=*/true);
    if (!(out_.points.back() == goal_world)) out_.points.push_back(goal_world);
    out_.reached_goal = true;
  }

  const Potential& potential_;
  const PolicyField& policy_;
  TraceOptions options_;
  GridGeometry g_;
  Vec2 pos_{};
  Vec2 goal_{};
  double best_ = 1.0;
  std::vector<std::int64_t> tree_;
  TracedPath out_;
};

}  // namespace

TracedPath trace_path(const Potential& potential, const PolicyField& policy, Vec2 start, Vec2 goal,
                      const TraceOptions& options) {
  return Tracer(potential, policy, options).run(start, goal);
}

}  // namespace ghpf
