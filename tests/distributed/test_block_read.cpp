// SPDX-License-Identifier: Apache-2.0
// The block readers of a distributed plan (read_npy_fitness_block, read_pgm_fitness_block)
// against the whole-file readers.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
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

namespace ghpf::io {
namespace {

// A binary PGM of w x h samples (8-bit, or 16-bit big-endian when maxval > 255), a comment in
// the header as users' files have.
void write_pgm(const std::filesystem::path& file, int w, int h, int maxval) {
  std::ofstream out(file, std::ios::binary);
  out << "P5\n# made by the test\n" << w << ' ' << h << '\n' << maxval << '\n';
  for (int k = 0; k < w * h; ++k) {
    const int v = (k * 37) % (maxval + 1);
    if (maxval > 255) out.put(static_cast<char>(v >> 8));
    out.put(static_cast<char>(v & 0xff));
  }
}

TEST(PgmBlock, EveryRowRangeEqualsTheImageLoadersRows) {
  test::TempDir dir;
  for (const int maxval : {255, 1000}) {
    const auto file = dir.path() / (maxval > 255 ? "m16.pgm" : "m8.pgm");
    const int w = 6, h = 9;
    write_pgm(file, w, h, maxval);
    const FitnessMap whole = image_to_fitness(read_image(file), 1.0, Vec2{});
    EXPECT_EQ((pgm_size(file)), (std::array<int, 2>{w, h}));
    for (int first = 0; first < h; ++first) {
      for (int count = 1; first + count <= h; ++count) {
        const FitnessBlock<2> b = read_pgm_fitness_block(file, first, count);
        EXPECT_EQ(b.whole.nx, w);
        EXPECT_EQ(b.whole.ny, h);
        ASSERT_EQ(b.block.geometry().ny, count);
        EXPECT_EQ(b.block.geometry().origin.y, first);
        for (int j = 0; j < count; ++j) {
          for (int i = 0; i < w; ++i) {
            ASSERT_EQ((b.block[CellIndex{{i, j}}]), (whole[CellIndex{{i, first + j}}]));
          }
        }
      }
    }
  }
}

TEST(PgmBlock, RefusesTextAndTruncatedFiles) {
  test::TempDir dir;
  const auto text = dir.path() / "t.pgm";
  std::ofstream(text) << "P2\n2 2\n255\n1 2 3 4\n";
  try {
    read_pgm_fitness_block(text, 0, 1);
    ADD_FAILURE() << "a P2 PGM was read by rows";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
  const auto cut = dir.path() / "c.pgm";
  std::ofstream(cut, std::ios::binary) << "P5\n4 4\n255\nabc";
  try {
    read_pgm_fitness_block(cut, 0, 1);
    ADD_FAILURE() << "a truncated PGM was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
  }
}

}  // namespace
}  // namespace ghpf::io
