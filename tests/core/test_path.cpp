// SPDX-License-Identifier: Apache-2.0
// The path guarantees: never enters P = 0 (Prop. 1), reaches the target from every admissible
// start (Prop. 6), smooth, and convergent under grid refinement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "path/descent.hpp"
#include "problems.hpp"

#include "guarantees.hpp"

namespace ghpf {
namespace {

using testing::expect_reaches_goal_from_everywhere;

TEST(Path, ReachesGoalFromEveryAdmissibleCellOnRandomMaps) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    FitnessMap p = testing::obstacle_map(32, 24, seed, 0.08 * seed, 0.0, seed % 2 == 1);
    p(1, 1) = p(30, 22) = 1.0;
    p(2, 1) = p(29, 22) = 1.0;  // keep the ends from being sealed in most seeds
    try {
      expect_reaches_goal_from_everywhere(p, {1, 1}, {30, 22}, "seed " + std::to_string(seed));
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath);
    }
  }
}

TEST(Path, ReachesGoalOutOfDeadEndsAndRoundCorners) {
  // A comb: dead-end corridors (where V is flat: a plateau, no descent direction) off a main
  // corridor, and walls with convex corners.
  FitnessMap p = testing::uniform_map(31, 21, 0.0);
  for (int i = 1; i < 30; ++i) p(i, 2) = 1.0;  // main corridor
  for (int i = 2; i < 30; i += 4) {
    for (int j = 3; j < 19; ++j) p(i, j) = 1.0;  // teeth
  }
  for (int j = 2; j < 20; ++j) p(29, j) = 1.0;
  expect_reaches_goal_from_everywhere(p, {1, 2}, {29, 19}, "comb");
}

TEST(Path, GradedNoiseAndNonUnitResolution) {
  FitnessMap p = testing::white_noise_map(30, 30, 21);
  p.geometry().resolution = 0.05;
  p.geometry().origin = {-3.0, 7.5};
  expect_reaches_goal_from_everywhere(p, {3, 3}, {26, 25}, "noise");
}

// Smoothness: in a uniform square with the source and sink on the diagonal the streamline is the
// straight diagonal; the traced path must not zig-zag around it.
TEST(Path, SmoothInUniformMedium) {
  const FitnessMap p = testing::uniform_map(64, 64);
  const Potential pot = solve_potential(p, {5, 5}, {58, 58});
  const PolicyField policy(pot);
  const TracedPath path = trace_path(pot, policy, {5.5, 5.5}, {58.5, 58.5});
  EXPECT_EQ(path.fallback_steps, 0);
  const PathMetrics m = evaluate_path(p, path.points);
  EXPECT_NEAR(m.length, std::sqrt(2.0) * 53.0, 0.5);
  EXPECT_LT(m.total_turning, 0.05);
  // Off the diagonal, the streamlines bow outwards, and must still turn one way only.
  const TracedPath bow = trace_path(pot, policy, {20.5, 5.5}, {58.5, 58.5});
  const PathMetrics mb = evaluate_path(p, bow.points);
  double signed_turning = 0.0;
  for (std::size_t k = 1; k + 1 < bow.points.size(); ++k) {
    const Vec2 a = bow.points[k] - bow.points[k - 1];
    const Vec2 b = bow.points[k + 1] - bow.points[k];
    signed_turning += std::atan2(a.x * b.y - a.y * b.x, dot(a, b));
  }
  EXPECT_EQ(bow.fallback_steps, 0);
  EXPECT_LT(mb.total_turning, 1.2 * std::abs(signed_turning) + 0.05);  // no back-and-forth
}

// The traced path converges as the grid is refined: the same smooth P sampled at h, h/2, h/4.
TEST(Path, ConvergesUnderRefinement) {
  auto trace_at = [](int n) {
    FitnessMap p = testing::uniform_map(n, n, 1.0, 1.0 / n);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n - 0.5;  // below the straight line: the path bows above
        const double y = (j + 0.5) / n - 0.3;
        p(i, j) = 1.0 - 0.9 * std::exp(-(x * x + y * y) / 0.02);  // a risky hill in the middle
      }
    }
    const GridGeometry& g = p.geometry();
    const Vec2 s{0.15, 0.5}, t{0.85, 0.5};
    const Potential pot = solve_potential(p, *g.cell_at(s), *g.cell_at(t));
    const PolicyField policy(pot);
    const TracedPath path = trace_path(pot, policy, s, t);
    EXPECT_EQ(path.fallback_steps, 0) << n;
    // Away from the start and goal cells the path keeps clear of the risky hill: it bows north.
    EXPECT_GT(path.points[path.points.size() / 2].y, 0.52) << n;
    return path.points;
  };
  // Distance from each point of a to the polyline b (one-sided Hausdorff, both ways).
  auto hausdorff = [](const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    auto one_way = [](const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
      double worst = 0.0;
      for (const Vec2 q : from) {
        double best = 1e9;
        for (std::size_t k = 0; k + 1 < to.size(); ++k) {
          const Vec2 d = to[k + 1] - to[k];
          const double len2 = dot(d, d);
          const double t = len2 > 0 ? std::clamp(dot(q - to[k], d) / len2, 0.0, 1.0) : 0.0;
          best = std::min(best, norm(q - (to[k] + t * d)));
        }
        worst = std::max(worst, best);
      }
      return worst;
    };
    return std::max(one_way(a, b), one_way(b, a));
  };
  const auto p32 = trace_at(32), p64 = trace_at(64), p128 = trace_at(128), p256 = trace_at(256);
  const double d1 = hausdorff(p32, p64), d2 = hausdorff(p64, p128), d3 = hausdorff(p128, p256);
  EXPECT_LT(d2, d1);
  EXPECT_LT(d3, d2);
  EXPECT_LT(d3, 0.01) << d1 << " " << d2 << " " << d3;  // a hundredth of the domain
  ::testing::Test::RecordProperty(
      "hausdorff", std::to_string(d1) + " " + std::to_string(d2) + " " + std::to_string(d3));
}

// The descent tree as it was first written (cell indices rebuilt per move, move_is_clear per
// neighbour): build_descent_tree, which tests a move with precomputed index steps, must give
// the same tree, since every path's fallback follows it.
template <int D>
std::vector<std::int64_t> reference_descent_tree(const BasicPotential<D>& potential) {
  const Geometry<D>& g = potential.v.geometry();
  const std::vector<double>& v = potential.v.storage();
  const std::size_t n = g.cell_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> ridge(n, kInf), length(n, kInf);
  std::vector<std::int64_t> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0);
  struct Entry {
    double ridge;
    double length;
    std::size_t cell;
    bool operator>(const Entry& o) const {
      return ridge != o.ridge ? ridge > o.ridge : length > o.length;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const std::size_t goal = g.index(potential.goal);
  ridge[goal] = v[goal];
  length[goal] = 0.0;
  parent[goal] = static_cast<std::int64_t>(goal);
  heap.push({ridge[goal], 0.0, goal});
  auto admissible = [&](const Index<D>& c) {
    return g.contains(c) && is_admissible(potential.state[c]);
  };
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if (done[e.cell]) continue;
    done[e.cell] = 1;
    const Index<D> c = g.cell_of_index(e.cell);
    Index<D> offset{};
    for (int axis = 0; axis < D; ++axis) offset[axis] = -1;
    while (true) {
      bool zero = true;
      Index<D> m = c;
      int moved = 0;
      for (int axis = 0; axis < D; ++axis) {
        m[axis] += offset[axis];
        zero = zero && offset[axis] == 0;
        moved += offset[axis] * offset[axis];
      }
      if (!zero && admissible(m) && detail::move_is_clear(potential, c, m) && !done[g.index(m)]) {
        const std::size_t k = g.index(m);
        const double r = std::max(e.ridge, v[k]);
        const double len = e.length + (moved == 1 ? 1.0 : std::sqrt(static_cast<double>(moved)));
        if (r < ridge[k] || (r == ridge[k] && len < length[k])) {
          ridge[k] = r;
          length[k] = len;
          parent[k] = static_cast<std::int64_t>(e.cell);
          heap.push({r, len, k});
        }
      }
      int axis = 0;
      while (axis < D && offset[axis] == 1) offset[axis++] = -1;
      if (axis == D) break;
      ++offset[axis];
    }
  }
  return parent;
}

template <int D>
void expect_reference_tree(int n, std::uint32_t seed) {
  Geometry<D> g{};
  g.nx = g.ny = n;
  if constexpr (D == 3) g.nz = n;
  g.resolution = 1.0;
  Fitness<D> p(g, 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& x : p.storage()) x = u(rng) < 0.15 ? 0.0 : 0.1 + 0.9 * u(rng);
  Index<D> goal{};
  for (int axis = 0; axis < D; ++axis) goal[axis] = n / 2;
  p[goal] = 1.0;
  for (const HpfSetting setting : {HpfSetting::kDirichlet, HpfSetting::kNeumannInflow}) {
    PotentialOptions o;
    o.setting = setting;
    const BasicPotential<D> potential = solve_goal_potential(p, goal, o);
    EXPECT_EQ(detail::build_descent_tree(potential), reference_descent_tree(potential))
        << D << "D seed " << seed << " " << hpf_setting_name(setting);
  }
}

TEST(DescentTree, IsTheReferenceDijkstraIn2DAnd3D) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    expect_reference_tree<2>(41, seed);
    expect_reference_tree<3>(13, seed);
  }
}

}  // namespace
}  // namespace ghpf
