// SPDX-License-Identifier: Apache-2.0
// The evaluator against hand-computed paths, on maps and in volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "ghpf/metrics/metrics.hpp"
#include "ghpf/metrics/path_distance.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

TEST(Metrics, StraightLineAcrossBands) {
  FitnessMap p = testing::uniform_map(4, 1, 1.0, 2.0);  // cells 2 m wide
  p(0, 0) = 1.0;
  p(1, 0) = 0.5;
  p(2, 0) = 0.25;
  p(3, 0) = 1.0;
  // From x = 1 (middle of cell 0) to x = 7 (middle of cell 3): 1 m at P=1, 2 m at 0.5,
  // 2 m at 0.25, 1 m at 1.
  const std::vector<Vec2> path{{1.0, 1.0}, {7.0, 1.0}};
  const PathMetrics m = evaluate_path(p, path);
  EXPECT_DOUBLE_EQ(m.length, 6.0);
  EXPECT_DOUBLE_EQ(m.risk, 1.0 + 4.0 + 8.0 + 1.0);
  EXPECT_DOUBLE_EQ(m.min_fitness, 0.25);
  EXPECT_DOUBLE_EQ(m.total_turning, 0.0);
}

TEST(Metrics, DiagonalSplitsAtEveryBoundary) {
  FitnessMap p = testing::uniform_map(3, 3);
  p(1, 1) = 0.5;
  const std::vector<Vec2> path{{0.0, 0.0}, {3.0, 3.0}};
  const PathMetrics m = evaluate_path(p, path);
  const double cell = std::sqrt(2.0);
  EXPECT_NEAR(m.length, 3 * cell, 1e-12);
  EXPECT_NEAR(m.risk, cell + 2 * cell + cell, 1e-12);
}

TEST(Metrics, TurningAndCurvatureOfAnL) {
  const FitnessMap p = testing::uniform_map(10, 10);
  const std::vector<Vec2> path{{1, 1}, {5, 1}, {5, 3}};
  const PathMetrics m = evaluate_path(p, path);
  EXPECT_NEAR(m.total_turning, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(m.max_curvature, (std::numbers::pi / 2) / 3.0, 1e-12);  // mean of 4 m and 2 m
  EXPECT_DOUBLE_EQ(m.length, 6.0);
}

TEST(Metrics, ForbiddenOrOutsideIsInfiniteRisk) {
  FitnessMap p = testing::uniform_map(5, 5);
  p(2, 2) = 0.0;
  const std::vector<Vec2> through{{0.5, 2.5}, {4.5, 2.5}};
  EXPECT_TRUE(std::isinf(evaluate_path(p, through).risk));
  EXPECT_EQ(evaluate_path(p, through).min_fitness, 0.0);
  const std::vector<Vec2> outside{{4.5, 4.5}, {6.0, 4.5}};
  EXPECT_TRUE(std::isinf(evaluate_path(p, outside).risk));
  const std::vector<Vec2> around{{0.5, 0.5}, {4.5, 0.5}};
  EXPECT_DOUBLE_EQ(evaluate_path(p, around).risk, 4.0);
}

TEST(Metrics, DegenerateSegmentsAreIgnored) {
  const FitnessMap p = testing::uniform_map(5, 5);
  const std::vector<Vec2> path{{1, 1}, {1, 1}, {2, 1}, {2, 1}, {3, 1}};
  const PathMetrics m = evaluate_path(p, path);
  EXPECT_DOUBLE_EQ(m.length, 2.0);
  EXPECT_DOUBLE_EQ(m.total_turning, 0.0);
  EXPECT_EQ(m.points, 5u);
}

// Hausdorff distance between polylines, against distances worked by hand.
TEST(PathDistance, HausdorffOfPolylines) {
  const std::vector<Vec2> line{{0.0, 0.0}, {10.0, 0.0}};
  // The same segment sampled differently: 0, whatever the vertices.
  const std::vector<Vec2> resampled{{0.0, 0.0}, {3.3, 0.0}, {7.1, 0.0}, {10.0, 0.0}};
  EXPECT_NEAR(hausdorff_distance<2>(line, resampled), 0.0, 1e-12);
  // A detour 2 up at x = 5: 2 from the line's side; the line's vertices are on the detour.
  const std::vector<Vec2> detour{{0.0, 0.0}, {5.0, 2.0}, {10.0, 0.0}};
  EXPECT_DOUBLE_EQ(hausdorff_distance<2>(line, detour), 2.0);
  EXPECT_DOUBLE_EQ(hausdorff_distance<2>(detour, line), 2.0);
  // A path that stops 3 short: the far end is 3 from the shorter path.
  const std::vector<Vec2> short_line{{0.0, 0.0}, {7.0, 0.0}};
  EXPECT_DOUBLE_EQ(hausdorff_distance<2>(line, short_line), 3.0);
  // One point; empty paths.
  const std::vector<Vec2> point{{0.0, 4.0}};
  EXPECT_DOUBLE_EQ(hausdorff_distance<2>(point, line), std::hypot(10.0, 4.0));
  const std::vector<Vec2> none;
  EXPECT_EQ(hausdorff_distance<2>(none, none), 0.0);
  EXPECT_TRUE(std::isinf(hausdorff_distance<2>(none, line)));
  // In 3D: a parallel segment 1 above, shifted.
  const std::vector<Vec3> a{{0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}};
  const std::vector<Vec3> b{{0.0, 0.0, 1.0}, {4.0, 0.0, 1.0}};
  EXPECT_DOUBLE_EQ(hausdorff_distance<3>(a, b), 1.0);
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
