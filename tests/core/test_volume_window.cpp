// SPDX-License-Identifier: Apache-2.0
// window_around and plan_voxel_pair: the cut-out box keeps every value and every world point.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ghpf/error.hpp"
#include "ghpf/grid/window.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

// Every voxel a different value, so a shifted copy cannot pass.
FitnessVolume numbered_volume(int nx, int ny, int nz) {
  FitnessVolume p(VolumeGeometry{nx, ny, nz, 0.5, {-3.0, 2.0, 10.0}});
  for (std::size_t n = 0; n < p.size(); ++n) p.storage()[n] = double(n + 1) / double(p.size());
  return p;
}

TEST(VolumeWindow, CopiesTheGrownBoxAndKeepsWorldPoints) {
  const FitnessVolume p = numbered_volume(10, 8, 7);
  const VolumeWindow w = window_around(p, {5, 4, 1}, {2, 3, 6}, 1);
  EXPECT_EQ(w.offset, (VoxelIndex{1, 2, 0}));
  // i: 2-1 .. 5+1; j: 3-1 .. 4+1; k: clipped to 0 .. 6 (7 - 1 is the top).
  EXPECT_EQ(w.p.geometry().nx, 6);
  EXPECT_EQ(w.p.geometry().ny, 4);
  EXPECT_EQ(w.p.geometry().nz, 7);
  EXPECT_EQ(w.p.geometry().resolution, 0.5);
  for (std::size_t n = 0; n < w.p.size(); ++n) {
    const VoxelIndex local = w.p.geometry().cell_of_index(n);
    const VoxelIndex whole{local.i + 1, local.j + 2, local.k};
    ASSERT_EQ(w.p[local], p[whole]);
    const Vec3 a = w.p.geometry().cell_center(local);
    const Vec3 b = p.geometry().cell_center(whole);
    ASSERT_NEAR(norm(a - b), 0.0, 1e-12);
    ASSERT_EQ(w.local(whole), local);
  }
}

TEST(VolumeWindow, ClipsToTheVolume) {
  const FitnessVolume p = numbered_volume(6, 5, 4);
  const VolumeWindow w = window_around(p, {0, 0, 0}, {5, 4, 3}, 1000000000);
  EXPECT_EQ(w.offset, (VoxelIndex{0, 0, 0}));
  EXPECT_EQ(w.p.storage(), p.storage());
  const VolumeWindow one = window_around(p, {3, 2, 1}, {3, 2, 1}, 0);
  EXPECT_EQ(one.p.size(), 1u);
  EXPECT_EQ(one.p.storage()[0], p(3, 2, 1));
}

TEST(VolumeWindow, RefusesBadCornersAndMargins) {
  const FitnessVolume p = numbered_volume(6, 5, 4);
  try {
    (void)window_around(p, {0, 0, 0}, {6, 0, 0}, 1);
    FAIL() << "a corner outside the volume was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
  }
  try {
    (void)window_around(p, {0, 0, 0}, {1, 1, 1}, -1);
    FAIL() << "a negative margin was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}

// A wall across x = 6 with a gap at its top (k = 7): the window plan's path, scored on the whole
// volume, has the risk it had on the window (same world frame) and ends at the whole volume's
// goal; a window too low for the gap has no path.
TEST(VolumeWindow, PlanOnAWindowIsInTheWholeVolumesFrame) {
  FitnessVolume p = testing::uniform_volume(24, 10, 8);
  for (int k = 0; k < 7; ++k) {
    for (int j = 0; j < 10; ++j) p(6, j, k) = 0.0;
  }
  const VoxelIndex a{2, 4, 1}, b{12, 5, 2};
  const VoxelPairPlan whole = plan_voxel_pair(p, a, b, -1);
  EXPECT_EQ(whole.voxels, p.size());
  const VoxelPairPlan windowed = plan_voxel_pair(p, a, b, 5);  // i 0 .. 17, j 0 .. 9, k 0 .. 7
  EXPECT_EQ(windowed.voxels, std::size_t{18} * 10 * 8);
  for (const VoxelPairPlan* r : {&whole, &windowed}) {
    ASSERT_TRUE(r->result.path.reached_goal());
    const Vec3 end = r->result.path.points.back();
    EXPECT_NEAR(norm(end - p.geometry().cell_center(b)), 0.0, 1e-9);
    const PathMetrics on_whole = evaluate_path(p, r->result.path.points);
    EXPECT_TRUE(std::isfinite(on_whole.risk));
    EXPECT_NEAR(on_whole.risk, r->result.metrics.risk, 1e-9 * on_whole.risk);
    EXPECT_GT(r->result.metrics.length,
              norm(p.geometry().cell_center(b) - p.geometry().cell_center(a)));
  }
  try {
    (void)plan_voxel_pair(p, a, b, 2);  // k 0 .. 4: the wall seals the window
    FAIL() << "a sealed window gave a path";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNoPath);
    // The whole volume's voxels, not the window's (offset (0, 2, 0)).
    EXPECT_NE(std::string(e.what()).find("goal voxel (12, 5, 2)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("window (0, 2, 0) .. (14, 7, 4)"), std::string::npos)
        << e.what();
  }
}

// Errors of a windowed problem name the whole volume's voxels, and are those of the whole volume.
TEST(VolumeWindow, EndpointErrorsNameTheWholeVolumesVoxels) {
  FitnessVolume p = testing::uniform_volume(12, 10, 8);
  p(6, 3, 3) = 0.0;
  for (const int margin : {-1, 0, 3}) {
    try {
      (void)plan_voxel_pair(p, {6, 3, 3}, {10, 8, 6}, margin);
      FAIL() << "a start in a wall was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
      EXPECT_NE(std::string(e.what()).find("start voxel (6, 3, 3) is forbidden"), std::string::npos)
          << e.what();
    }
    try {
      (void)plan_voxel_pair(p, {2, 2, 2}, {6, 3, 3}, margin);
      FAIL() << "a goal in a wall was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
      EXPECT_NE(std::string(e.what()).find("goal voxel (6, 3, 3) is forbidden"), std::string::npos)
          << e.what();
    }
    try {
      (void)plan_voxel_pair(p, {4, 5, 6}, {4, 5, 6}, margin);
      FAIL() << "start == goal was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
      EXPECT_NE(std::string(e.what()).find("same voxel (4, 5, 6)"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ghpf
