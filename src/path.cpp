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
  Tracer(const Potential& potential, const PolicyField& policy, const TraceOptions& options,
         std::vector<std::int64_t>& tree)
      : potential_(potential),
        policy_(policy),
        options_(options),
        g_(potential.v.geometry()),
        tree_(tree) {}

  TracedPath run(Vec2 start_world, Vec2 goal_world) {
    pos_ = g_.world_to_grid(start_world);
    goal_ = g_.world_to_grid(goal_world);
    const std::optional<CellIndex> c0 = cell_of(pos_);
    if (!c0 || !is_admissible(potential_.state[*c0])) {
      throw Error(ErrorCode::kInvalidProblem, "path start is not in an admissible cell");
    }
    out_.points.push_back(start_world);
    best_ = v_of(*c0);
    if (*c0 == potential_.start) leave_source();
    // Each continuous phase ends by reaching the goal or by a stall; a stall is followed by a
    // descent-tree walk that ends strictly below every V seen so far, so phases cannot repeat
    // and the loop ends. The step cap is a second guard: past it, only the tree is followed.
    const double budget_cells =
        8.0 * (g_.nx + g_.ny) + 4.0 * static_cast<double>(potential_.unknowns);
    const long max_steps = static_cast<long>(budget_cells / options_.step_cells) + 1000;
    double since_progress = 0.0;
    while (!near_goal()) {
      if (options_.max_length_cells > 0.0 && arc_ >= options_.max_length_cells) {
        return std::move(out_);  // a look-ahead: the path so far, reached_goal false
      }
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
  std::optional<CellIndex> cell_of(Vec2 g) const { return g_.cell_at_grid(g); }
  double v_of(CellIndex c) const { return potential_.v[c]; }
  bool admissible(int i, int j) const {
    return g_.contains({i, j}) && is_admissible(potential_.state(i, j));
  }
  bool near_goal() const {
    const std::optional<CellIndex> c = cell_of(pos_);
    return (c && *c == potential_.goal) || norm(pos_ - goal_) <= options_.goal_radius_cells;
  }

  // Every cell the segment passes through is admissible (a grid walk in the manner of
  // Amanatides & Woo). Passing exactly through a cell corner needs both side cells, so a step
  // never slips between two diagonal forbidden cells.
  bool segment_clear(Vec2 a, Vec2 b) const {
    const std::optional<CellIndex> ca = cell_of(a);
    const std::optional<CellIndex> cb = cell_of(b);
    if (!ca || !cb) return false;
    int i = ca->i;
    int j = ca->j;
    if (!admissible(i, j)) return false;
    const Vec2 d = b - a;
    const int si = d.x > 0 ? 1 : (d.x < 0 ? -1 : 0);
    const int sj = d.y > 0 ? 1 : (d.y < 0 ? -1 : 0);
    constexpr double kNever = 2.0;
    auto first_crossing = [](double from, double delta, int cell, int step) {
      if (step == 0) return kNever;
      const double line = step > 0 ? cell + 1.0 : static_cast<double>(cell);
      return (line - from) / delta;
    };
    double tx = first_crossing(a.x, d.x, i, si);
    double ty = first_crossing(a.y, d.y, j, sj);
    const double dtx = si != 0 ? 1.0 / std::abs(d.x) : kNever;
    const double dty = sj != 0 ? 1.0 / std::abs(d.y) : kNever;
    while (i != cb->i || j != cb->j) {
      if (std::min(tx, ty) > 1.0) break;  // rounding at the end cell
      if (tx == ty) {
        if (!admissible(i + si, j) || !admissible(i, j + sj)) return false;
        i += si;
        j += sj;
        tx += dtx;
        ty += dty;
      } else if (tx < ty) {
        i += si;
        tx += dtx;
      } else {
        j += sj;
        ty += dty;
      }
      if (!admissible(i, j)) return false;
    }
    return admissible(cb->i, cb->j);
  }

  std::optional<Vec2> direction(Vec2 p) const {
    const Vec2 u = policy_.at_grid(p);
    const double m = norm(u);
    if (!(m > kFlat)) return std::nullopt;
    return (1.0 / m) * u;
  }

  // The start cell is the source, and streamlines fan out of it: inside it u points radially
  // away from its centre, so an off-centre start point would pick its streamline by where it
  // happens to sit. Leave instead on the streamline of the source itself: from the centre along
  // u there (the net, regular part of the field), straight to where that ray exits the cell.
  void leave_source() {
    const Vec2 centre{potential_.start.i + 0.5, potential_.start.j + 0.5};
    const std::optional<Vec2> d = direction(centre);
    if (!d) return;  // a symmetric source: the stall fallback picks the way out
    const double tx = d->x != 0.0 ? 0.5 / std::abs(d->x) : 1e300;
    const double ty = d->y != 0.0 ? 0.5 / std::abs(d->y) : 1e300;
    const Vec2 exit = centre + (std::min(tx, ty) * (1.0 + 1e-9)) * *d;
    if (norm(exit - pos_) == 0.0 || !segment_clear(pos_, exit)) return;
    accept(exit);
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
      accept(q);
      return h;
    }
    return slide();
  }

  void accept(Vec2 q) {
    arc_ += norm(q - pos_);
    pos_ = q;
    out_.points.push_back(g_.grid_to_world(q));
    ++out_.rk4_steps;
  }

  // At a convex obstacle corner the interpolated u can point straight at the corner, where the
  // true flow splits. Slide along the axis that carries more of u instead, if that is clear.
  std::optional<double> slide() {
    const Vec2 u = policy_.at_grid(pos_);
    if (!(norm(u) > kFlat)) return std::nullopt;
    const Vec2 along_x{u.x > 0 ? 1.0 : -1.0, 0.0};
    const Vec2 along_y{0.0, u.y > 0 ? 1.0 : -1.0};
    const bool x_first = std::abs(u.x) >= std::abs(u.y);
    for (const Vec2 axis : {x_first ? along_x : along_y, x_first ? along_y : along_x}) {
      if ((axis.x != 0.0 ? u.x : u.y) == 0.0) continue;
      for (double h = options_.step_cells; h >= options_.min_step_cells; h *= 0.5) {
        const Vec2 q = pos_ + h * axis;
        if (!segment_clear(pos_, q)) continue;
        accept(q);
        ++out_.slide_steps;
        return h;
      }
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
      const Vec2 centre{cell.i + 0.5, cell.j + 0.5};
      arc_ += norm(centre - pos_);
      pos_ = centre;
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
  double arc_ = 0.0;                 // arc length traced so far, cells
  std::vector<std::int64_t>& tree_;  // built on the first stall, shared by later traces
  TracedPath out_;
};

}  // namespace

PathTracer::PathTracer(const Potential& potential, const PolicyField& policy, TraceOptions options)
    : potential_(potential), policy_(policy), options_(options) {}

TracedPath PathTracer::trace(Vec2 start, Vec2 goal) {
  return Tracer(potential_, policy_, options_, descent_tree_).run(start, goal);
}

TracedPath trace_path(const Potential& potential, const PolicyField& policy, Vec2 start, Vec2 goal,
                      const TraceOptions& options) {
  return PathTracer(potential, policy, options).trace(start, goal);
}

}  // namespace ghpf
