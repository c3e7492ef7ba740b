// SPDX-License-Identifier: Apache-2.0
// The block reader of a distributed plan (read_npy_fitness_block) against the whole-file reader.
#include <gtest/gtest.h>

#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/io/npy.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::TempDir;

std::vector<double> ramp(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = static_cast<double>(k % 97) / 96.0;
  return v;
}

TEST(NpyBlock, EveryRowRangeOfAMapEqualsTheWholeFilesRows) {
  TempDir dir;
  const auto file = dir.path() / "m.npy";
  const int nx = 7, ny = 11;
  write_npy(file, ramp(nx * ny), {static_cast<std::size_t>(ny), static_cast<std::size_t>(nx)});
  GridGeometry placed;
  placed.nx = nx;
  placed.ny = ny;
  placed.resolution = 0.25;
  placed.origin = {-3.0, 5.0};
  write_grid_sidecar(file, placed, {11, 7}, "P", "1");
  const FitnessMap whole = read_npy_fitness(file);
  for (int first = 0; first < ny; ++first) {
    for (int count = 1; first + count <= ny; ++count) {
      const FitnessBlock<2> b = read_npy_fitness_block<2>(file, first, count);
      EXPECT_EQ(b.whole.nx, nx);
      EXPECT_EQ(b.whole.ny, ny);
      EXPECT_EQ(b.whole.resolution, 0.25);
      EXPECT_EQ(b.whole.origin, whole.geometry().origin);
      EXPECT_EQ(b.first, first);
      ASSERT_EQ(b.block.geometry().ny, count);
      EXPECT_EQ(b.block.geometry().origin.y, 5.0 + 0.25 * first);
      for (int j = 0; j < count; ++j) {
        for (int i = 0; i < nx; ++i) {
          ASSERT_EQ((b.block[CellIndex{{i, j}}]), (whole[CellIndex{{i, first + j}}]));
        }
      }
    }
  }
}

TEST(NpyBlock, SlabsOfAVolumeEqualTheWholeFilesSlabs) {
  TempDir dir;
  const auto file = dir.path() / "v.npy";
  write_npy(file, ramp(3 * 4 * 5), {5, 4, 3});
  const FitnessVolume whole = read_npy_fitness_volume(file);
  const FitnessBlock<3> b = read_npy_fitness_block<3>(file, 2, 3);
  EXPECT_EQ(b.whole.nz, 5);
  ASSERT_EQ(b.block.geometry().nz, 3);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ((b.block[VoxelIndex{{i, j, k}}]), (whole[VoxelIndex{{i, j, k + 2}}]));
      }
    }
  }
}

TEST(NpyBlock, RefusesWhatTheWholeReaderRefuses) {
  TempDir dir;
  const auto file = dir.path() / "v.npy";
  write_npy(file, ramp(60), {5, 4, 3});
  // A volume is not a map, and rows outside the grid are no block of it.
  EXPECT_THROW(read_npy_fitness_block<2>(file, 0, 1), Error);
  EXPECT_THROW(read_npy_fitness_block<3>(file, 4, 2), Error);
  try {
    read_npy_fitness_block<2>(file, 0, 1);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
  }
}

}  // namespace
}  // namespace ghpf::io
