// SPDX-License-Identifier: Apache-2.0
#include "ghpf/volume_path.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "ghpf/error.hpp"
#include "volume_descent.hpp"

namespace ghpf {

namespace {

// Below this |u| (V per voxel) the direction of u is rounding noise.
constexpr double kFlat = 1e-13;

class VolumeTracer {
 public:
  VolumeTracer(const VolumePotential& potential, const VolumePolicy& policy,
               const TraceOptions& options)
      : potential_(potential), policy_(policy), options_(options), g_(potential.v.geometry()) {}

  VolumePath run(Vec3 start_world, Vec3 goal_world) {
    pos_ = g_.world_to_grid(start_world);
    goal_ = g_.world_to_grid(goal_world);
    const std::optional<VoxelIndex> c0 = g_.voxel_at_grid(pos_);
    if (!c0 || !admissible(*c0)) {
      throw Error(ErrorCode::kInvalidProblem, "path start is not in an admissible voxel");
    }
    out_.points.push_back(start_world);
    best_ = potential_.v[*c0];
    if (*c0 == potential_.start) leave_source();
    // As in 2D: each continuous phase ends at the goal or in a stall, and a stall is followed
    // by a descent that ends strictly below every V seen so far, so phases cannot repeat. The
    // step cap is a second guard: past it, only the descent search is followed.
    const double budget_voxels = 8.0 * (g_.nx + g_.ny + g_.nz) +
                                 4.0 * std::min(static_cast<double>(potential_.unknowns), 1e7);
    const long max_steps = static_cast<long>(budget_voxels / options_.step_cells) + 1000;
    double since_progress = 0.0;
    while (!near_goal()) {
      if (out_.rk4_steps > max_steps) {
        descend(/*to_goal=*/true);
        break;
      }
      const std::optional<double> h = continuous_step();
      if (h) {
        const double v = potential_.v[*g_.voxel_at_grid(pos_)];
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

 private:
  bool admissible(VoxelIndex c) const {
    return g_.contains(c) && is_admissible(potential_.state[c]);
  }
  bool near_goal() const {
    const std::optional<VoxelIndex> c = g_.voxel_at_grid(pos_);
    return (c && *c == potential_.goal) || norm(pos_ - goal_) <= options_.goal_radius_cells;
  }

  // Every voxel the segment passes through is admissible: a voxel walk in the manner of
  // Amanatides & Woo. Where the segment crosses two or three voxel planes at once (through an
  // edge or a corner) every voxel around that edge or corner must be admissible, so a step never
  // slips between diagonal walls.
  bool segment_clear(Vec3 a, Vec3 b) const {
    const std::optional<VoxelIndex> ca = g_.voxel_at_grid(a);
    const std::optional<VoxelIndex> cb = g_.voxel_at_grid(b);
    if (!ca || !cb) return false;
    VoxelIndex cur = *ca;
    if (!admissible(cur)) return false;
    const Vec3 d = b - a;
    constexpr double kNever = 2.0;
    int step[3];
    double next[3];
    double delta[3];
    for (int axis = 0; axis < 3; ++axis) {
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
      const double t = std::min({next[0], next[1], next[2]});
      if (t > 1.0) break;  // rounding at the end voxel
      bool crossing[3];
      int crossings = 0;
      for (int axis = 0; axis < 3; ++axis) {
        crossing[axis] = next[axis] == t;
        crossings += crossing[axis];
      }
      if (crossings > 1) {
        // Through an edge or a corner: every voxel of the box spanned by the crossed planes.
        for (int mask = 1; mask < 8; ++mask) {
          VoxelIndex side = cur;
          bool used = true;
          for (int axis = 0; axis < 3; ++axis) {
            if (!(mask & (1 << axis))) continue;
            used = used && crossing[axis];
            side[axis] += step[axis];
          }
          if (used && !admissible(side)) return false;
        }
      }
      for (int axis = 0; axis < 3; ++axis) {
        if (!crossing[axis]) continue;
        cur[axis] += step[axis];
        next[axis] += delta[axis];
      }
      if (!admissible(cur)) return false;
    }
    return admissible(*cb);
  }

  std::optional<Vec3> direction(Vec3 p) const {
    const Vec3 u = policy_.at_grid(p);
    const double m = norm(u);
    if (!(m > kFlat)) return std::nullopt;
    return (1.0 / m) * u;
  }

  // As in 2D: leave the source voxel on the streamline of the source itself, from its centre
  // along u there, straight to where that ray exits the voxel (an off-centre start point would
  // otherwise pick its streamline by where it happens to sit in the fan).
  void leave_source() {
    const VoxelIndex s = potential_.start;
    const Vec3 centre{s.i + 0.5, s.j + 0.5, s.k + 0.5};
    const std::optional<Vec3> d = direction(centre);
    if (!d) return;  // a symmetric source: the stall fallback picks the way out
    double t = 1e300;
    for (int axis = 0; axis < 3; ++axis) {
      if ((*d)[axis] != 0.0) t = std::min(t, 0.5 / std::abs((*d)[axis]));
    }
    const Vec3 exit = centre + (t * (1.0 + 1e-9)) * *d;
    if (norm(exit - pos_) == 0.0 || !segment_clear(pos_, exit)) return;
    accept(exit);
  }

  // One RK4 step of dx/ds = u/|u| in arc length, halving the step until the segment is clear.
  // Returns the step length taken, or nullopt on a stall.
  std::optional<double> continuous_step() {
    for (double h = options_.step_cells; h >= options_.min_step_cells; h *= 0.5) {
      const std::optional<Vec3> k1 = direction(pos_);
      if (!k1) return std::nullopt;
      const std::optional<Vec3> k2 = direction(pos_ + (0.5 * h) * *k1);
      if (!k2) continue;
      const std::optional<Vec3> k3 = direction(pos_ + (0.5 * h) * *k2);
      if (!k3) continue;
      const std::optional<Vec3> k4 = direction(pos_ + h * *k3);
      if (!k4) continue;
      const Vec3 q = pos_ + (h / 6.0) * (*k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
      if (!segment_clear(pos_, q)) continue;
      accept(q);
      return h;
    }
    return slide();
  }

  void accept(Vec3 q) {
    pos_ = q;
    out_.points.push_back(g_.grid_to_world(q));
    ++out_.rk4_steps;
  }

  // At a convex wall edge or corner the interpolated u can point straight into it, where the
  // true flow splits. Slide along the axes that carry u instead, the largest component first.
  std::optional<double> slide() {
    const Vec3 u = policy_.at_grid(pos_);
    if (!(norm(u) > kFlat)) return std::nullopt;
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return std::abs(u[a]) > std::abs(u[b]); });
    for (const int axis : order) {
      if (u[axis] == 0.0) continue;
      Vec3 e{};
      e[axis] = u[axis] > 0 ? 1.0 : -1.0;
      for (double h = options_.step_cells; h >= options_.min_step_cells; h *= 0.5) {
        const Vec3 q = pos_ + h * e;
        if (!segment_clear(pos_, q)) continue;
        accept(q);
        ++out_.slide_steps;
        return h;
      }
    }
    return std::nullopt;
  }

  // Follows the descent search voxel by voxel to a voxel below every V seen so far (or to the
  // goal). Each move is clear (its bounding box is admissible), so it stays inside admissible
  // voxels from any point of the first voxel.
  void descend(bool to_goal) {
    const VoxelIndex from = *g_.voxel_at_grid(pos_);
    for (const VoxelIndex c : detail::descent_path(potential_, from, best_, to_goal)) {
      pos_ = {c.i + 0.5, c.j + 0.5, c.k + 0.5};
      out_.points.push_back(g_.voxel_center(c));
      ++out_.fallback_steps;
      best_ = std::min(best_, potential_.v[c]);
    }
  }

  void finish(Vec3 goal_world) {
    if (!segment_clear(pos_, goal_)) descend(/*to_goal=*/true);
    if (!(out_.points.back() == goal_world)) out_.points.push_back(goal_world);
    out_.reached_goal = true;
  }

  const VolumePotential& potential_;
  const VolumePolicy& policy_;
  TraceOptions options_;
  VolumeGeometry g_;
  Vec3 pos_{};
  Vec3 goal_{};
  double best_ = 1.0;
  VolumePath out_;
};

}  // namespace

VolumePath trace_path(const VolumePotential& potential, const VolumePolicy& policy, Vec3 start,
                      Vec3 goal, const TraceOptions& options) {
  return VolumeTracer(potential, policy, options).run(start, goal);
}

}  // namespace ghpf
