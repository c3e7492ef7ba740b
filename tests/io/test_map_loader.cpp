// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/map_loader.hpp"

#include <gtest/gtest.h>

#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

TEST(LoadMap, Nav2YamlGivesFitnessWithUnknownAtOneHalf) {
  TempDir dir;
  test::write_bytes(dir / "m.pgm", std::string("P5\n3 1\n255\n") + std::string("\x00\xfe\xa0", 3));
  test::write_bytes(dir / "m.yaml",
                    "image: m.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  LoadedMap m = load_map(dir / "m.yaml");
  EXPECT_EQ(m.kind, "nav2");
  EXPECT_DOUBLE_EQ(m.fitness(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.fitness(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(m.fitness(2, 0), 0.5);  // grey 160 is unknown
  EXPECT_DOUBLE_EQ(m.fitness.geometry().resolution, 0.5);
  EXPECT_EQ(m.fitness.geometry().origin, (Vec2{1.0, 2.0}));
  MapLoadOptions options;
  options.unknown_fitness = 0.2;
  EXPECT_DOUBLE_EQ(load_map(dir / "m.yaml", options).fitness(2, 0), 0.2);
  test::write_bytes(dir / "m.yml", test::read_bytes(dir / "m.yaml"));
  EXPECT_EQ(load_map(dir / "m.yml").kind, "nav2");
}

TEST(LoadMap, TestmapYamlOfNav2) {
  const LoadedMap m = load_map(test::test_data("nav2/testmap.yaml"));
  EXPECT_EQ(m.fitness.nx(), 10);
  EXPECT_EQ(m.fitness.ny(), 10);
  EXPECT_DOUBLE_EQ(m.fitness(0, 0), 1.0);  // bottom-left: free in nav2's expected grid
  EXPECT_DOUBLE_EQ(m.fitness(0, 1), 0.0);
}

TEST(LoadMap, ImagesAreUsedDirectlyAsBrightness) {
  TempDir dir;
  write_gray(dir / "p.png", 2, 1, {0, 51});
  LoadedMap m = load_map(dir / "p.png");
  EXPECT_EQ(m.kind, "image");
  EXPECT_DOUBLE_EQ(m.fitness(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.fitness(1, 0), 0.2);
  EXPECT_DOUBLE_EQ(m.fitness.geometry().resolution, 1.0);
  MapLoadOptions options;
  options.resolution = 0.25;
  options.origin = Vec2{-1.0, 3.0};
  write_gray(dir / "p.pgm", 2, 1, {0, 255});
  m = load_map(dir / "p.pgm", options);
  EXPECT_DOUBLE_EQ(m.fitness(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(m.fitness.geometry().resolution, 0.25);
  EXPECT_EQ(m.fitness.geometry().origin, (Vec2{-1.0, 3.0}));
}

TEST(LoadMap, MovingAiAndNpyAndAnExplicitFormat) {
  TempDir dir;
  test::write_bytes(dir / "m.map", "type octile\nheight 1\nwidth 2\nmap\n.@\n");
  LoadedMap m = load_map(dir / "m.map");
  EXPECT_EQ(m.kind, "movingai");
  EXPECT_DOUBLE_EQ(m.fitness(0, 0), 1.0);

  write_npy(dir / "p.npy", {0.5, 1.0}, {1, 2});
  MapLoadOptions options;
  options.resolution = 2.0;
  m = load_map(dir / "p.npy", options);
  EXPECT_EQ(m.kind, "npy");
  EXPECT_DOUBLE_EQ(m.fitness(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(m.fitness.geometry().resolution, 2.0);

  test::write_bytes(dir / "grid.txt", "type octile\nheight 1\nwidth 1\nmap\nT\n");
  options = {};
  options.format = MapFormat::kMovingAi;
  EXPECT_DOUBLE_EQ(load_map(dir / "grid.txt", options).fitness(0, 0), 0.0);
}

TEST(LoadMap, ErrorsNameTheFile) {
  TempDir dir;
  test::write_bytes(dir / "grid.txt", "");
  expect_error([&] { load_map(dir / "grid.txt"); }, ErrorCode::kUsage, {"grid.txt", "'.txt'"});
  write_npy(dir / "bad.npy", {0.5, 1.5}, {1, 2});
  expect_error([&] { load_map(dir / "bad.npy"); }, ErrorCode::kInvalidMap,
               {"bad.npy", "cell (1, 0)", "greater than 1"});
  MapLoadOptions options;
  options.unknown_fitness = 2.0;
  expect_error([&] { load_map(dir / "bad.npy", options); }, ErrorCode::kUsage, {"unknown_fitness"});
  options = {};
  options.resolution = -1.0;
  expect_error([&] { load_map(dir / "bad.npy", options); }, ErrorCode::kUsage, {"resolution"});
  expect_error([&] { load_map(dir / "absent.yaml"); }, ErrorCode::kIo, {"absent.yaml"});
}

}  // namespace
}  // namespace ghpf::io
