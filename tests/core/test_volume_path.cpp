// SPDX-License-Identifier: Apache-2.0
// The 3D path guarantees: never enters P = 0 (Prop. 1), reaches the target from every
// admissible start, straight in a uniform box, convergent under refinement; and the 3D scores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "problems.hpp"

#include "guarantees.hpp"

namespace ghpf {
namespace {

using testing::expect_reaches_goal_from_everywhere;

TEST(VolumePath, ReachesGoalFromEveryAdmissibleVoxelOfRandomVolumes) {
  int solved = 0;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    FitnessVolume p = testing::obstacle_volume(12, 10, 8, seed, 0.06 * seed, seed % 2 == 1);
    p(1, 1, 1) = p(2, 1, 1) = p(10, 8, 6) = p(9, 8, 6) = 1.0;
    try {
      expect_reaches_goal_from_everywhere(p, {1, 1, 1}, {10, 8, 6}, "seed " + std::to_string(seed));
      ++solved;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath);
    }
  }
  EXPECT_GE(solved, 4);
}

TEST(VolumePath, ReachesGoalOutOfDeadEndsAndRoundEdges) {
  // A building of floors joined by one shaft each, alternating ends, with dead-end rooms off
  // the corridors: flat V (no descent direction), convex wall edges and corners, diagonal walls.
  FitnessVolume p = testing::uniform_volume(13, 7, 9, 0.0);
  for (int floor = 0; floor < 4; ++floor) {
    const int k = 2 * floor + 1;
    for (int i = 1; i < 12; ++i) p(i, 1, k) = 1.0;  // corridor
    for (int i = 2; i < 12; i += 3) {
      for (int j = 2; j < 6; ++j) p(i, j, k) = 1.0;  // dead-end rooms
    }
    if (floor < 3) p(floor % 2 == 0 ? 11 : 1, 1, k + 1) = 1.0;  // shaft to the next floor
  }
  p(5, 5, 3) = p(6, 4, 3) = 1.0;  // two voxels touching only along an edge
  expect_reaches_goal_from_everywhere(p, {1, 1, 1}, {11, 5, 7}, "floors");
}

TEST(VolumePath, GradedNoiseAndNonUnitResolution) {
  FitnessVolume p = testing::obstacle_volume(10, 10, 10, 11, 0.0);
  p.geometry().resolution = 0.05;
  p.geometry().origin = {-3.0, 7.5, 100.0};
  expect_reaches_goal_from_everywhere(p, {1, 1, 1}, {8, 8, 8}, "noise");
}

TEST(VolumePath, StraightInUniformBox) {
  const FitnessVolume p = testing::uniform_volume(24, 24, 24);
  const VolumePotential pot = solve_potential(p, {3, 3, 3}, {20, 20, 20});
  const VolumePolicy policy(pot);
  const VolumePath path = trace_path(pot, policy, {3.5, 3.5, 3.5}, {20.5, 20.5, 20.5});
  EXPECT_EQ(path.fallback_steps, 0);
  const PathMetrics m = evaluate_path(p, path.points);
  EXPECT_NEAR(m.length, std::sqrt(3.0) * 17.0, 0.3);
  EXPECT_LT(m.total_turning, 0.05);
  EXPECT_NEAR(m.risk, m.length, 1e-9);  // P = 1: risk is length (eq. 5)
}

// The same smooth P sampled at h, h/2, h/4: the path converges.
TEST(VolumePath, ConvergesUnderRefinement) {
  auto trace_at = [](int n) {
    FitnessVolume p = testing::uniform_volume(n, n, n, 1.0, 1.0 / n);
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const double x = (i + 0.5) / n - 0.5;  // a risky ball below the straight line
          const double y = (j + 0.5) / n - 0.35;
          const double z = (k + 0.5) / n - 0.5;
          p(i, j, k) = 1.0 - 0.9 * std::exp(-(x * x + y * y + z * z) / 0.02);
        }
      }
    }
    const Vec3 s{0.15, 0.5, 0.5}, t{0.85, 0.5, 0.5};
    const VolumePlanResult r = plan(p, s, t);
    EXPECT_EQ(r.path.fallback_steps, 0) << n;
    EXPECT_GT(r.path.points[r.path.points.size() / 2].y, 0.52) << n;  // it bows away
    return r.path.points;
  };
  auto hausdorff = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    auto one_way = [](const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
      double worst = 0.0;
      for (const Vec3 q : from) {
        double best = 1e9;
        for (std::size_t k = 0; k + 1 < to.size(); ++k) {
          const Vec3 d = to[k + 1] - to[k];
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
  const auto p12 = trace_at(12), p24 = trace_at(24), p48 = trace_at(48);
  const double d1 = hausdorff(p12, p24), d2 = hausdorff(p24, p48);
  EXPECT_LT(d2, d1);
  EXPECT_LT(d2, 0.02) << d1 << " " << d2;
  ::testing::Test::RecordProperty("hausdorff", std::to_string(d1) + " " + std::to_string(d2));
}

TEST(VolumePath, StartOutsideOrForbiddenIsRefused) {
  FitnessVolume p = testing::uniform_volume(5, 5, 5);
  p(2, 2, 2) = 0.0;
  EXPECT_THROW((void)plan(p, {0.5, 0.5, 5.5}, {4.5, 4.5, 4.5}), Error);
  const VolumePotential pot = solve_potential(p, {0, 0, 0}, {4, 4, 4});
  const VolumePolicy policy(pot);
  try {
    (void)trace_path(pot, policy, {2.5, 2.5, 2.5}, {4.5, 4.5, 4.5});
    ADD_FAILURE() << "traced from a forbidden voxel";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
  }
}

TEST(VolumePolicy, NoComponentIntoWallsAndCentresAreFaceMeans) {
  FitnessVolume p = testing::obstacle_volume(8, 7, 6, 4, 0.2);
  p(0, 0, 0) = p(7, 6, 5) = 1.0;
  const VolumePotential pot = solve_potential(p, {0, 0, 0}, {7, 6, 5});
  const VolumePolicy policy(pot);
  const VolumeGeometry& g = p.geometry();
  for (std::size_t n = 0; n < p.size(); ++n) {
    const VoxelIndex c = g.cell_of_index(n);
    if (!is_admissible(pot.state[c])) {
      EXPECT_EQ(norm(policy.at_cell_centre(c)), 0.0);
      continue;
    }
    for (int axis = 0; axis < 3; ++axis) {
      VoxelIndex d = c;
      d[axis] += 1;
      const bool closed = !g.contains(d) || !is_admissible(pot.state[d]);
      // On the face itself, sampled at several tangential spots: zero normal component at a
      // wall or the boundary.
      for (const double tb : {0.1, 0.5, 0.9}) {
        Vec3 q{c.i + tb, c.j + tb, c.k + tb};
        q[axis] = c[axis] + 1.0 - 1e-12;
        if (closed) {
          EXPECT_NEAR(policy.at_grid(q)[axis], 0.0, 1e-11);
        }
      }
      if (!closed) {
        EXPECT_EQ(policy.face(axis, c), -(pot.v[d] - pot.v[c]));
      }
    }
  }
}

TEST(VolumeMetrics, RiskIsExactAcrossVoxels) {
  FitnessVolume p = testing::uniform_volume(4, 1, 1, 1.0, 2.0);
  p(1, 0, 0) = 0.5;
  p(2, 0, 0) = 0.25;
  const std::vector<Vec3> path = {{1.0, 1.0, 1.0}, {7.0, 1.0, 1.0}};
  const PathMetrics m = evaluate_path(p, path);
  EXPECT_NEAR(m.length, 6.0, 1e-12);
  EXPECT_NEAR(m.risk, 1.0 + 2.0 / 0.5 + 2.0 / 0.25 + 1.0, 1e-12);
  EXPECT_EQ(m.min_fitness, 0.25);
  // A right-angle turn in 3D: pi/2 of turning, curvature = angle / mean segment length.
  const std::vector<Vec3> bend = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}};
  const PathMetrics b = evaluate_path(testing::uniform_volume(2, 2, 2), bend);
  EXPECT_NEAR(b.total_turning, M_PI / 2, 1e-12);
  EXPECT_NEAR(b.max_curvature, M_PI / 2, 1e-12);
  // Through a P = 0 voxel: infinite risk; outside the volume counts as P = 0.
  p(3, 0, 0) = 0.0;
  EXPECT_TRUE(std::isinf(evaluate_path(p, path).risk));
  const std::vector<Vec3> out = {{1.0, 1.0, 1.0}, {1.0, 1.0, 3.0}};
  EXPECT_EQ(evaluate_path(p, out).min_fitness, 0.0);
}

}  // namespace
}  // namespace ghpf
