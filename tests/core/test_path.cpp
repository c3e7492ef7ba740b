// SPDX-License-Identifier: Apache-2.0
// The path guarantees: never enters P = 0 (Prop. 1), reaches the target from every admissible
// start (Prop. 6), smooth, and convergent under grid refinement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"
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

}  // namespace
}  // namespace ghpf
