// SPDX-License-Identifier: Apache-2.0
// The 3D path guarantees on real geometry: a window of the Warframe map A1 where its walls are
// densest, traced from sampled admissible voxels.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "ghpf/io/movingai3d.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"
#include "guarantees.hpp"

namespace ghpf {
namespace {

// The side-s cube of `p` whose centre 16^3 block holds the most blocked voxels.
FitnessVolume densest_window(const FitnessVolume& p, int side) {
  const VolumeGeometry& g = p.geometry();
  constexpr int kBlock = 16;
  const int bx = g.nx / kBlock, by = g.ny / kBlock, bz = g.nz / kBlock;
  std::vector<int> blocked(static_cast<std::size_t>(bx) * by * bz, 0);
  for (int k = 0; k < bz * kBlock; ++k) {
    for (int j = 0; j < by * kBlock; ++j) {
      for (int i = 0; i < bx * kBlock; ++i) {
        if (p(i, j, k) == 0.0) {
          ++blocked[(static_cast<std::size_t>(k / kBlock) * by + j / kBlock) * bx + i / kBlock];
        }
      }
    }
  }
  const auto best =
      static_cast<std::size_t>(std::max_element(blocked.begin(), blocked.end()) - blocked.begin());
  const int ci = static_cast<int>(best % bx) * kBlock + kBlock / 2;
  const int cj = static_cast<int>((best / bx) % by) * kBlock + kBlock / 2;
  const int ck = static_cast<int>(best / (static_cast<std::size_t>(bx) * by)) * kBlock + kBlock / 2;
  const VoxelIndex lo{std::clamp(ci - side / 2, 0, g.nx - side),
                      std::clamp(cj - side / 2, 0, g.ny - side),
                      std::clamp(ck - side / 2, 0, g.nz - side)};
  FitnessVolume w(
      VolumeGeometry{side, side, side, 1.0, {double(lo.i), double(lo.j), double(lo.k)}});
  for (int k = 0; k < side; ++k) {
    for (int j = 0; j < side; ++j) {
      for (int i = 0; i < side; ++i) w(i, j, k) = p(lo.i + i, lo.j + j, lo.k + k);
    }
  }
  return w;
}

// The free voxel nearest to `corner`.
VoxelIndex free_near(const FitnessVolume& p, VoxelIndex corner) {
  const VolumeGeometry& g = p.geometry();
  VoxelIndex best{};
  long best_d = -1;
  for (std::size_t n = 0; n < p.size(); ++n) {
    const VoxelIndex c = g.cell_of_index(n);
    const long d = long(c.i - corner.i) * (c.i - corner.i) +
                   long(c.j - corner.j) * (c.j - corner.j) +
                   long(c.k - corner.k) * (c.k - corner.k);
    if (p[c] > 0.0 && (best_d < 0 || d < best_d)) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

TEST(VolumePathMovingAi, A1DensestWindowFromSampledVoxels) {
  const std::filesystem::path map = GHPF_SHARED_DATA_DIR "/movingai/3d/A1.3dmap";
  if (!std::filesystem::exists(map)) GTEST_SKIP() << "shared data not present: " << map;
  const FitnessVolume w = densest_window(io::read_movingai_3dmap(map), 40);
  const std::size_t walls =
      static_cast<std::size_t>(std::count(w.storage().begin(), w.storage().end(), 0.0));
  EXPECT_GT(walls, w.size() / 50) << "the window should hold real walls";
  const VoxelIndex s = free_near(w, {0, 0, 0});
  const VoxelIndex t = free_near(w, {39, 39, 39});
  const VolumePotential pot = solve_potential(w, s, t);
  std::vector<VoxelIndex> starts;  // every 97th voxel that is admissible: about 660 starts
  const VolumeGeometry& g = w.geometry();
  for (std::size_t n = 0; n < w.size(); n += 97) {
    const VoxelIndex c = g.cell_of_index(n);
    if (is_admissible(pot.state[c])) starts.push_back(c);
  }
  const int traced = testing::expect_reaches_goal_from(pot, starts, g.cell_center(t), "A1");
  ASSERT_EQ(traced, static_cast<int>(starts.size()));
  EXPECT_GT(traced, 300);
}

}  // namespace
}  // namespace ghpf
