// SPDX-License-Identifier: Apache-2.0
#include "ghpf/path/tracer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "ghpf/error.hpp"
#include "path/descent.hpp"

namespace ghpf {

namespace {

// Below this |u| (V per cell) the direction of u is rounding noise.
constexpr double kFlat = 1e-13;

template <int D>
class Tracer {
 public:
  Tracer(const BasicPotential<D>& potential, const Policy<D>& policy, const TraceOptions& options,
         std::unique_ptr<detail::DescentTree<D>>& tree)
      : potential_(potential),
        policy_(policy),
        options_(options),
        g_(potential.v.geometry()),
        tree_(tree) {}

  BasicTracedPath<D> run(const Vec<D>& start_world, const Vec<D>& goal_world) {
    pos_ = g_.world_to_grid(start_world);
    goal_ = g_.world_to_grid(goal_world);
    const std::optional<Index<D>> c0 = g_.cell_at_grid(pos_);
    if (!c0 || !admissible(*c0)) {
      throw Error(ErrorCode::kInvalidProblem,
                  std::string("path start is not in an admissible ") + kCellWord<D>);
    }
    out_.points.push_back(start_world);
    best_ = potential_.v[*c0];
    if (*c0 == potential_.start) leave_source();
    // Each continuous phase ends by reaching the goal or by a stall; a stall is followed by a
    // descent that ends strictly below every V seen so far, so phases cannot repeat and the
    // loop ends. The step cap is a second guard: past it, only the descent is followed.
    double extents = 0.0;
    for (int axis = 0; axis < D; ++axis) extents += g_.extent(axis);
    const double budget_cells =
        8.0 * extents + 4.0 * std::min(static_cast<double>(potential_.unknowns), 1e7);
    const long max_steps = static_cast<long>(budget_cells / options_.step_cells) + 1000;
    double since_progress = 0.0;
    while (!near_goal()) {
      if (options_.max_length_cells > 0.0 && arc_ >= options_.max_length_cells) {
        out_.status = TraceStatus::kLookAhead;  // the path so far
        return std::move(out_);
      }
      if (out_.rk4_steps > max_steps) {
        descend(/*to_goal=*/true);
        break;
      }
      const std::optional<double> h = continuous_step();
      if (h) {
        const double v = potential_.v[*g_.cell_at_grid(pos_)];
        if (v < best_) {
          best_ = v;
          since_progress = 0.0;
        } else {
          since_progress += *h;
        }
        if (since_progress <= options_.stall_cells) continue;
      }
      since_progress = 0.0;
      descend(/*to_goal=*/false);
    }
    finish(goal_world);
    return std::move(out_);
  }

  // One leg of a trace handed between ranks (detail::trace_leg): run's loop, with the local
  // descent in place of the tree, until the point leaves the rows [row_first, row_end).
  detail::LegEnd leg(int row_first, int row_end, long max_steps, const Vec<D>& goal_world,
                     detail::TraceLeg<D>& leg, std::vector<Vec<D>>& points) {
    using Mode = typename detail::TraceLeg<D>::Mode;
    pos_ = leg.pos;
    goal_ = g_.world_to_grid(goal_world);
    best_ = leg.best;
    arc_ = leg.arc;
    out_.rk4_steps = 0;
    out_.slide_steps = 0;
    out_.fallback_steps = 0;
    // The last point of the path: this leg's, else where the last leg left it.
    auto last_point = [&] {
      return out_.points.empty() ? g_.grid_to_world(pos_) : out_.points.back();
    };
    auto store = [&](detail::LegEnd end) {
      leg.pos = pos_;
      leg.best = best_;
      leg.arc = arc_;
      leg.rk4_steps += out_.rk4_steps;
      leg.slide_steps += out_.slide_steps;
      leg.fallback_steps += out_.fallback_steps;
      points.insert(points.end(), out_.points.begin(), out_.points.end());
      out_.points.clear();
      return end;
    };
    if (!leg.left_source) {
      const std::optional<Index<D>> c0 = g_.cell_at_grid(pos_);
      if (!c0 || !admissible(*c0)) {
        throw Error(ErrorCode::kInvalidProblem,
                    std::string("path start is not in an admissible ") + kCellWord<D>);
      }
      out_.points.push_back(g_.grid_to_world(pos_));
      best_ = potential_.v[*c0];
      if (*c0 == potential_.start) leave_source();
      leg.left_source = true;
    }
    for (;;) {
      const std::optional<Index<D>> cell = g_.cell_at_grid(pos_);
      if (!cell || (*cell)[D - 1] < row_first || (*cell)[D - 1] >= row_end) {
        return store(detail::LegEnd::kLeftRows);
      }
      if (leg.mode == Mode::kStream) {
        if (near_goal()) {
          if (at_goal_cell() || segment_clear(pos_, goal_)) {
            if (!(last_point() == goal_world)) out_.points.push_back(goal_world);
            return store(detail::LegEnd::kReachedGoal);
          }
          leg.mode = Mode::kDescendToGoal;
          continue;
        }
        if (options_.max_length_cells > 0.0 && arc_ >= options_.max_length_cells) {
          return store(detail::LegEnd::kLookAhead);
        }
        if (leg.rk4_steps + out_.rk4_steps > max_steps) {
          leg.mode = Mode::kDescendToGoal;
          continue;
        }
        const std::optional<double> h = continuous_step();
        if (h) {
          const double v = potential_.v[*g_.cell_at_grid(pos_)];
          if (v < best_) {
            best_ = v;
            leg.since_progress = 0.0;
          } else {
            leg.since_progress += *h;
          }
          if (leg.since_progress <= options_.stall_cells) continue;
        }
        leg.since_progress = 0.0;
        leg.mode = Mode::kDescend;
        continue;
      }
      // The local descent, one cell a pass.
      if (*cell == potential_.goal) {
        if (leg.mode == Mode::kDescendToGoal) {
          if (!(last_point() == goal_world)) out_.points.push_back(goal_world);
          return store(detail::LegEnd::kReachedGoal);
        }
        leg.mode = Mode::kStream;  // near_goal closes on the goal point from its cell
        continue;
      }
      const Index<D> next = lowest_neighbour(*cell);
      Vec<D> centre{};
      for (int axis = 0; axis < D; ++axis) centre[axis] = next[axis] + 0.5;
      arc_ += norm(centre - pos_);
      pos_ = centre;
      out_.points.push_back(g_.cell_center(next));
      ++out_.fallback_steps;
      if (leg.mode == Mode::kDescend && potential_.v[next] < best_) {
        best_ = potential_.v[next];
        leg.mode = Mode::kStream;
      }
    }
  }

 private:
  bool admissible(const Index<D>& c) const {
    return g_.contains(c) && is_admissible(potential_.state[c]);
  }
  bool at_goal_cell() const {
    const std::optional<Index<D>> c = g_.cell_at_grid(pos_);
    return c && *c == potential_.goal;
  }
  bool near_goal() const {
    return at_goal_cell() || norm(pos_ - goal_) <= options_.goal_radius_cells;
  }

  // Every cell the segment passes through is admissible: a cell walk in the manner of
  // Amanatides & Woo. Where the segment crosses two or three cell planes at once (through a
  // corner or an edge) every cell around that corner or edge must be admissible, so a step
  // never slips between two diagonal walls.
  bool segment_clear(const Vec<D>& a, const Vec<D>& b) const {
    const std::optional<Index<D>> ca = g_.cell_at_grid(a);
    const std::optional<Index<D>> cb = g_.cell_at_grid(b);
    if (!ca || !cb) return false;
    Index<D> cur = *ca;
    if (!admissible(cur)) return false;
    const Vec<D> d = b - a;
    constexpr double kNever = 2.0;
    int step[D];
    double next[D];
    double delta[D];
    for (int axis = 0; axis < D; ++axis) {
      step[axis] = d[axis] > 0 ? 1 : (d[axis] < 0 ? -1 : 0);
      if (step[axis] == 0) {
        next[axis] = delta[axis] = kNever;
        continue;
      }
      const double line = step[axis] > 0 ? cur[axis] + 1.0 : static_cast<double>(cur[axis]);
      next[axis] = (line - a[axis]) / d[axis];
      delta[axis] = 1.0 / std::abs(d[axis]);
    }
    while (!(cur == *cb)) {
      const double t = *std::min_element(next, next + D);
      if (t > 1.0) break;  // rounding at the end cell
      bool crossing[D];
      int crossings = 0;
      for (int axis = 0; axis < D; ++axis) {
        crossing[axis] = next[axis] == t;
        crossings += crossing[axis];
      }
      if (crossings > 1) {
        // Through a corner or an edge: every cell of the box spanned by the crossed planes.
        for (int mask = 1; mask < (1 << D); ++mask) {
          Index<D> side = cur;
          bool used = true;
          for (int axis = 0; axis < D; ++axis) {
            if (!(mask & (1 << axis))) continue;
            used = used && crossing[axis];
            side[axis] += step[axis];
          }
          if (used && !admissible(side)) return false;
        }
      }
      for (int axis = 0; axis < D; ++axis) {
        if (!crossing[axis]) continue;
        cur[axis] += step[axis];
        next[axis] += delta[axis];
      }
      if (!admissible(cur)) return false;
    }
    return admissible(*cb);
  }

  std::optional<Vec<D>> direction(const Vec<D>& p) const {
    const Vec<D> u = policy_.at_grid(p);
    const double m = norm(u);
    if (!(m > kFlat)) return std::nullopt;
    return (1.0 / m) * u;
  }

  // The start cell is the source, and streamlines fan out of it: inside it u points radially
  // away from its centre, so an off-centre start point would pick its streamline by where it
  // happens to sit. Leave instead on the streamline of the source itself: from the centre along
  // u there (the net, regular part of the field), straight to where that ray exits the cell.
  void leave_source() {
    Vec<D> centre{};
    for (int axis = 0; axis < D; ++axis) centre[axis] = potential_.start[axis] + 0.5;
    const std::optional<Vec<D>> d = direction(centre);
    if (!d) return;  // a symmetric source: the stall fallback picks the way out
    double t = 1e300;
    for (int axis = 0; axis < D; ++axis) {
      if ((*d)[axis] != 0.0) t = std::min(t, 0.5 / std::abs((*d)[axis]));
    }
    const Vec<D> exit = centre + (t * (1.0 + 1e-9)) * *d;
    if (norm(exit - pos_) == 0.0 || !segment_clear(pos_, exit)) return;
    accept(exit);
  }

  // One RK4 step of dx/ds = u/|u| (arc length, eq. 7 normalised), halving the step until the
  // segment is clear. Returns the step length taken, or nullopt on a stall.
  std::optional<double> continuous_step() {
    for (double h = options_.step_cells; h >= options_.min_step_cells; h *= 0.5) {
      const std::optional<Vec<D>> k1 = direction(pos_);
      if (!k1) return std::nullopt;
      const std::optional<Vec<D>> k2 = direction(pos_ + (0.5 * h) * *k1);
      if (!k2) continue;
      const std::optional<Vec<D>> k3 = direction(pos_ + (0.5 * h) * *k2);
      if (!k3) continue;
      const std::optional<Vec<D>> k4 = direction(pos_ + h * *k3);
      if (!k4) continue;
      const Vec<D> q = pos_ + (h / 6.0) * (*k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
      if (!segment_clear(pos_, q)) continue;
      accept(q);
      return h;
    }
    return slide();
  }

  void accept(const Vec<D>& q) {
    arc_ += norm(q - pos_);
    pos_ = q;
    out_.points.push_back(g_.grid_to_world(q));
    ++out_.rk4_steps;
  }

  // At a convex wall corner or edge the interpolated u can point straight into it, where the
  // true flow splits. Slide along the axes that carry u instead, the largest component first
  // (x before y before z on a tie).
  std::optional<double> slide() {
    const Vec<D> u = policy_.at_grid(pos_);
    if (!(norm(u) > kFlat)) return std::nullopt;
    int order[D];
    for (int axis = 0; axis < D; ++axis) order[axis] = axis;
    std::stable_sort(order, order + D,
                     [&](int a, int b) { return std::abs(u[a]) > std::abs(u[b]); });
    for (const int axis : order) {
      if (u[axis] == 0.0) continue;
      Vec<D> e{};
      e[axis] = u[axis] > 0 ? 1.0 : -1.0;
      for (double h = options_.step_cells; h >= options_.min_step_cells; h *= 0.5) {
        const Vec<D> q = pos_ + h * e;
        if (!segment_clear(pos_, q)) continue;
        accept(q);
        ++out_.slide_steps;
        return h;
      }
    }
    return std::nullopt;
  }

  // Follows the descent tree cell by cell until a cell strictly below every V seen so far (or
  // the goal). Each move is clear (its bounding box is admissible), so it stays inside
  // admissible cells from any point of the first cell.
  void descend(bool to_goal) {
    if (!tree_) tree_ = std::make_unique<detail::DescentTree<D>>(potential_);
    std::size_t c = g_.index(*g_.cell_at_grid(pos_));
    const std::size_t goal = g_.index(potential_.goal);
    while (c != goal) {
      const std::int64_t next = tree_->parent(c);
      if (next < 0) {
        throw Error(ErrorCode::kInternal,
                    std::string("descent tree does not cover an admissible ") + kCellWord<D>);
      }
      c = static_cast<std::size_t>(next);
      const Index<D> cell = g_.cell_of_index(c);
      Vec<D> centre{};
      for (int axis = 0; axis < D; ++axis) centre[axis] = cell[axis] + 0.5;
      arc_ += norm(centre - pos_);
      pos_ = centre;
      out_.points.push_back(g_.cell_center(cell));
      ++out_.fallback_steps;
      if (!to_goal && potential_.v[cell] < best_) {
        best_ = potential_.v[cell];
        return;
      }
    }
  }

  // The admissible neighbour of c (8- / 26-connected, every cell of the move's bounding box
  // admissible) of lowest V, strictly below V(c); the first in z, y, x order on a tie.
  Index<D> lowest_neighbour(const Index<D>& c) const {
    const double here = potential_.v[c];
    double lowest = here;
    std::optional<Index<D>> best;
    int total = 1;
    for (int axis = 0; axis < D; ++axis) total *= 3;
    for (int n = 0; n < total; ++n) {
      Index<D> off{};
      int rest = n;
      for (int axis = D - 1; axis >= 0; --axis) {  // z (or y) outermost
        int stride = 1;
        for (int a = 0; a < axis; ++a) stride *= 3;
        off[axis] = rest / stride - 1;
        rest %= stride;
      }
      Index<D> d = c;
      bool moved = false;
      for (int axis = 0; axis < D; ++axis) {
        d[axis] += off[axis];
        moved = moved || off[axis] != 0;
      }
      if (!moved || !admissible(d) || !(potential_.v[d] < lowest)) continue;
      bool clear = true;  // every cell of the bounding box of c and d
      for (int m = 1; m < total && clear; ++m) {
        Index<D> e = c;
        int r = m;
        for (int axis = 0; axis < D; ++axis) {
          if (r % 3 == 1) e[axis] = d[axis];
          r /= 3;
        }
        clear = admissible(e);
      }
      if (!clear) continue;
      lowest = potential_.v[d];
      best = d;
    }
    if (!best) {
      throw Error(ErrorCode::kInternal,
                  std::string("the band descent found no lower neighbour of a ") + kCellWord<D> +
                      " (a local minimum of V)");
    }
    return *best;
  }

  // The trace is within the goal radius or in the goal cell: the last leg, straight where it is
  // clear, else by the descent into the goal cell (from where the straight leg stays inside
  // it). Reached only when the path ends at the goal point from the goal cell or a clear leg.
  void finish(const Vec<D>& goal_world) {
    if (!segment_clear(pos_, goal_)) descend(/*to_goal=*/true);
    if (!at_goal_cell() && !segment_clear(pos_, goal_)) {
      throw Error(ErrorCode::kInternal, "the traced path could not close on the goal");
    }
    if (!(out_.points.back() == goal_world)) out_.points.push_back(goal_world);
    out_.status = TraceStatus::kReachedGoal;
  }

  const BasicPotential<D>& potential_;
  const Policy<D>& policy_;
  TraceOptions options_;
  Geometry<D> g_;
  Vec<D> pos_{};
  Vec<D> goal_{};
  double best_ = 1.0;
  double arc_ = 0.0;                               // arc length traced so far, cells
  std::unique_ptr<detail::DescentTree<D>>& tree_;  // started on the first stall, kept
  BasicTracedPath<D> out_;
};

}  // namespace

template <int D>
BasicPathTracer<D>::BasicPathTracer(const BasicPotential<D>& potential, const Policy<D>& policy,
                                    TraceOptions options)
    : potential_(potential), policy_(policy), options_(options) {}

template <int D>
BasicPathTracer<D>::BasicPathTracer(const BasicPathTracer& other)
    : potential_(other.potential_),
      policy_(other.policy_),
      options_(other.options_),
      descent_tree_(other.descent_tree_
                        ? std::make_unique<detail::DescentTree<D>>(*other.descent_tree_)
                        : nullptr) {}

template <int D>
BasicPathTracer<D>::BasicPathTracer(BasicPathTracer&& other) noexcept
    : potential_(other.potential_),
      policy_(other.policy_),
      options_(other.options_),
      descent_tree_(std::move(other.descent_tree_)) {}

template <int D>
BasicPathTracer<D>::~BasicPathTracer() = default;

template <int D>
BasicTracedPath<D> BasicPathTracer<D>::trace(const Vec<D>& start, const Vec<D>& goal) {
  return Tracer<D>(potential_, policy_, options_, descent_tree_).run(start, goal);
}

template <int D>
BasicTracedPath<D> trace_path(const BasicPotential<D>& potential, const Policy<D>& policy,
                              const Vec<D>& start, const Vec<D>& goal,
                              const TraceOptions& options) {
  return BasicPathTracer<D>(potential, policy, options).trace(start, goal);
}

namespace detail {

template <int D>
LegEnd trace_leg(const BasicPotential<D>& potential, const Policy<D>& policy,
                 const TraceOptions& options, int row_first, int row_end, long max_rk4_steps,
                 const Vec<D>& goal_world, TraceLeg<D>& leg, std::vector<Vec<D>>& points) {
  std::unique_ptr<DescentTree<D>> unused;
  return Tracer<D>(potential, policy, options, unused)
      .leg(row_first, row_end, max_rk4_steps, goal_world, leg, points);
}

template LegEnd trace_leg<2>(const BasicPotential<2>&, const Policy<2>&, const TraceOptions&, int,
                             int, long, const Vec<2>&, TraceLeg<2>&, std::vector<Vec<2>>&);
template LegEnd trace_leg<3>(const BasicPotential<3>&, const Policy<3>&, const TraceOptions&, int,
                             int, long, const Vec<3>&, TraceLeg<3>&, std::vector<Vec<3>>&);

}  // namespace detail

template class BasicPathTracer<2>;
template class BasicPathTracer<3>;
template BasicTracedPath<2> trace_path<2>(const BasicPotential<2>&, const Policy<2>&, const Vec<2>&,
                                          const Vec<2>&, const TraceOptions&);
template BasicTracedPath<3> trace_path<3>(const BasicPotential<3>&, const Policy<3>&, const Vec<3>&,
                                          const Vec<3>&, const TraceOptions&);

}  // namespace ghpf
