// SPDX-License-Identifier: Apache-2.0
// P maps written and read back: exact for .npy, to the step promised for the 8-bit formats.
#include "ghpf/io/map_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ghpf/io/map_loader.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

// 101 columns holding P = 0, 0.01, ..., 1 and a second row of irrational values.
FitnessMap levels_map() {
  FitnessMap p({101, 2, 0.25, {-3.5, 12.0}});
  for (int i = 0; i <= 100; ++i) {
    p(i, 0) = i / 100.0;
    p(i, 1) = std::fmod(0.1 + i * 0.618034, 1.0);
  }
  return p;
}

TEST(WriteFitnessMap, NpyIsExactAndPlaced) {
  TempDir dir;
  const FitnessMap p = levels_map();
  write_fitness_map(dir / "p.npy", p);
  EXPECT_EQ(map_output_files(dir / "p.npy").size(), 2u);
  const LoadedMap back = load_map(dir / "p.npy");
  EXPECT_EQ(back.fitness.storage(), p.storage());
  EXPECT_EQ(back.fitness.geometry().resolution, 0.25);
  EXPECT_EQ(back.fitness.geometry().origin, (Vec2{-3.5, 12.0}));
}

TEST(WriteFitnessMap, Nav2YamlReadsBackEveryHundredthExactly) {
  TempDir dir;
  const FitnessMap p = levels_map();
  write_fitness_map(dir / "m.yaml", p, {"made by a test"});
  const std::string yaml = test::read_bytes(dir / "m.yaml");
  EXPECT_EQ(yaml.rfind("# made by a test\nimage: m.pgm\nmode: scale\n", 0), 0u) << yaml;
  const LoadedMap back = load_map(dir / "m.yaml");
  EXPECT_EQ(back.kind, "nav2");
  EXPECT_EQ(back.fitness.geometry().origin, (Vec2{-3.5, 12.0}));
  EXPECT_EQ(back.fitness.geometry().resolution, 0.25);
  for (int i = 0; i <= 100; ++i) {
    EXPECT_NEAR(back.fitness(i, 0), i / 100.0, 1e-12) << i;  // nav2 reads occupancy i/100
    EXPECT_NEAR(back.fitness(i, 1), p(i, 1), 0.005 + 1e-12) << i;
  }
}

TEST(WriteFitnessMap, GreyImageIsNorthUpInSteps) {
  TempDir dir;
  FitnessMap p({3, 2, 1.0, {}}, std::vector<double>{0.0, 0.5, 1.0, 0.2, 0.4, 0.6});
  write_fitness_map(dir / "p.png", p);
  write_fitness_map(dir / "p.pgm", p);
  for (const char* name : {"p.png", "p.pgm"}) {
    const LoadedMap back = load_map(dir / name);
    for (std::size_t k = 0; k < p.size(); ++k) {
      EXPECT_NEAR(back.fitness.storage()[k], p.storage()[k], 0.5 / 255 + 1e-12) << name << k;
    }
  }
  // Row 0 of the file is the north row (P row 1).
  const std::string pgm = test::read_bytes(dir / "p.pgm");
  EXPECT_EQ(static_cast<unsigned char>(pgm[pgm.size() - 6]), std::nearbyint(255 * 0.2));
}

TEST(WriteFitnessMap, RefusesBadExtensionsAndInvalidP) {
  TempDir dir;
  const FitnessMap p({2, 1, 1.0, {}}, 0.5);
  expect_error([&] { write_fitness_map(dir / "p.txt", p); }, ErrorCode::kUsage, {"p.txt"});
  const FitnessMap bad({2, 1, 1.0, {}}, 1.5);
  expect_error([&] { write_fitness_map(dir / "p.yaml", bad); }, ErrorCode::kInvalidMap);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace ghpf::io
