// SPDX-License-Identifier: Apache-2.0
// Elevation models: the georeferenced Jacksboro DEM and a sidecar-placed .npy.
#include "ghpf/io/dem.hpp"

#include <gtest/gtest.h>

#include "ghpf/io/npy.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::shared_data;
using test::TempDir;

TEST(ReadDem, GeoreferencedJacksboroHasMetricCellsAndSouthRowFirst) {
  GHPF_REQUIRE_SHARED("terrain/jacksboro_elevation_m.npy");
  const auto npy = shared_data("terrain/jacksboro_elevation_m.npy");
  const Dem dem = read_dem(npy, shared_data("terrain/jacksboro_elevation_m.json"), std::nullopt);
  EXPECT_EQ(dem.z.nx(), 403);
  EXPECT_EQ(dem.z.ny(), 344);
  // 3 arc-seconds at 36.59 N: about 74.6 m east-west and 92.5 m north-south.
  EXPECT_NEAR(dem.dx, 74.6, 0.1);
  EXPECT_NEAR(dem.dy, 92.5, 0.1);
  const NpyArray raw = read_npy(npy);
  EXPECT_EQ(dem.z(5, 0), raw.data[343 * 403 + 5]);  // file row 343 (south) is row 0
  EXPECT_EQ(dem.z(7, 343), raw.data[7]);
}

TEST(ReadDem, SidecarOrResolutionPlacesAPlainArray) {
  TempDir dir;
  const GridGeometry g{3, 2, 30.0, {100.0, 200.0}};
  write_npy(dir / "z.npy", {1, 2, 3, 4, 5, 6}, {2, 3});
  expect_error([&] { read_dem(dir / "z.npy", std::nullopt, std::nullopt); }, ErrorCode::kUsage,
               {"--dem-resolution"});
  const Dem by_option = read_dem(dir / "z.npy", std::nullopt, 10.0);
  EXPECT_EQ(by_option.dx, 10.0);
  EXPECT_EQ(by_option.z(1, 1), 5.0);  // no flip: row 0 south
  write_grid_sidecar(dir / "z.npy", g, {2, 3}, "elevation", "m");
  const Dem placed = read_dem(dir / "z.npy", std::nullopt, std::nullopt);
  EXPECT_EQ(placed.dy, 30.0);
  EXPECT_EQ(placed.origin, (Vec2{100.0, 200.0}));
}

TEST(ReadDem, GeoreferenceMustMatchTheArray) {
  TempDir dir;
  write_npy(dir / "z.npy", {1, 2, 3, 4, 5, 6}, {2, 3});
  test::write_bytes(dir / "g.json",
                    R"({"ymin": 36.7, "ymax": 36.4, "dx": 0.001, "dy": 0.001,
                        "shape_rows_cols": [3, 2]})");
  expect_error([&] { read_dem(dir / "z.npy", dir / "g.json", std::nullopt); }, ErrorCode::kFormat,
               {"shape_rows_cols"});
}

// Issue 14 (the dem fuzzer's invariant): a georeference at or past a pole, or cells whose extent
// overflows, gave negative or infinite cell sizes that were refused later as a usage error of
// `ghpf map terrain` ("DEM cell sizes must be positive"), or blamed the positive dx.
TEST(ReadDem, GeoreferenceAndCellSizesMustGiveAFiniteExtent) {
  TempDir dir;
  write_npy(dir / "z.npy", {1, 2, 3, 4, 5, 6}, {2, 3});
  const auto georef = [&](const std::string& lats, const std::string& cell) {
    test::write_bytes(dir / "g.json", "{" + lats + ", \"dx\": " + cell + ", \"dy\": " + cell +
                                          ", \"shape_rows_cols\": [2, 3]}");
    return dir / "g.json";
  };
  expect_error(
      [&] { read_dem(dir / "z.npy", georef(R"("ymin": 100, "ymax": 99)", "0.001"), std::nullopt); },
      ErrorCode::kFormat, {"g.json", "latitudes in [-90, 90]"});
  expect_error(
      [&] { read_dem(dir / "z.npy", georef(R"("ymin": 90, "ymax": 90)", "0.001"), std::nullopt); },
      ErrorCode::kFormat, {"g.json", "not a pole"});
  expect_error(
      [&] {
        read_dem(dir / "z.npy", georef(R"("ymin": 36.7, "ymax": 36.4)", "1e306"), std::nullopt);
      },
      ErrorCode::kFormat, {"g.json", "no finite, positive extent"});
  expect_error(
      [&] { read_dem(dir / "z.npy", georef(R"("ymin": 36.7, "ymax": 36.4)", "-1"), std::nullopt); },
      ErrorCode::kFormat, {"g.json", "positive degrees"});
  EXPECT_NO_THROW(
      read_dem(dir / "z.npy", georef(R"("ymin": 89.9, "ymax": 89.8)", "0.001"), std::nullopt));

  expect_error([&] { read_dem(dir / "z.npy", std::nullopt, 1e308); }, ErrorCode::kUsage,
               {"z.npy", "--dem-resolution", "no finite, positive extent"});
  write_grid_sidecar(dir / "z.npy", GridGeometry{3, 2, 1e308, {0.0, 0.0}}, {2, 3}, "elevation",
                     "m");
  expect_error([&] { read_dem(dir / "z.npy", std::nullopt, std::nullopt); }, ErrorCode::kFormat,
               {"z.npy.json", "'resolution'", "no finite, positive extent"});
}

}  // namespace
}  // namespace ghpf::io
