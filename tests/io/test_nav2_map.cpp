// SPDX-License-Identifier: Apache-2.0
// nav2 map_server semantics, checked against nav2's own expected grid and against hand-made
// images whose occupancy follows from nav2's map_io.cpp (Eigen version, 2025).
#include "ghpf/io/nav2_map.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ghpf/io/image.hpp"
#include "ghpf/io/map_loader.hpp"
#include "io/io_test_util.hpp"
#include "io/png_test_encoder.hpp"

namespace ghpf::io {
namespace {

using test::bytes;
using test::expect_error;
using test::TempDir;

// nav2's testmap_expected_occupancy_rosorder.csv: row 0 is the bottom image row.
std::vector<std::vector<int>> read_expected_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<int>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<int> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stoi(cell));
    rows.push_back(row);
  }
  return rows;
}

void expect_grid(const Field<std::int8_t>& grid, const std::vector<std::vector<int>>& rows) {
  ASSERT_EQ(static_cast<std::size_t>(grid.ny()), rows.size());
  for (int j = 0; j < grid.ny(); ++j) {
    ASSERT_EQ(static_cast<std::size_t>(grid.nx()), rows[j].size());
    for (int i = 0; i < grid.nx(); ++i) {
      EXPECT_EQ(grid(i, j), rows[j][i]) << "cell (" << i << ", " << j << ")";
    }
  }
}

// One row of pixels as a map: writes the image and a YAML with the given extra keys.
Field<std::int8_t> occupancy_of(const TempDir& dir, const std::string& image_name,
                                const std::string& image_bytes, const std::string& keys) {
  test::write_bytes(dir / image_name, image_bytes);
  test::write_bytes(dir / "map.yaml",
                    "image: " + image_name + "\nresolution: 1.0\norigin: [0, 0, 0]\n" + keys);
  return load_nav2_occupancy(read_nav2_yaml(dir / "map.yaml"));
}

std::vector<int> row_values(const Field<std::int8_t>& grid) {
  return std::vector<int>(grid.storage().begin(), grid.storage().end());
}

std::string pgm_row(std::initializer_list<int> pixels) {
  return "P5\n" + std::to_string(pixels.size()) + " 1\n255\n" + bytes(pixels);
}

const std::string kTrinary = "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
const std::string kScale01 = "mode: scale\nnegate: 0\noccupied_thresh: 1.0\nfree_thresh: 0.0\n";

// ---- nav2's own test vector ----------------------------------------------------------------

TEST(Nav2Yaml, ReadsTheTestmapKeys) {
  const auto yaml = test::test_data("nav2/testmap.yaml");
  const Nav2MapInfo info = read_nav2_yaml(yaml);
  EXPECT_EQ(info.image, yaml.parent_path() / "testmap.png");
  EXPECT_DOUBLE_EQ(info.resolution, 0.1);
  EXPECT_EQ(info.origin, (Vec2{2.0, 3.0}));
  EXPECT_DOUBLE_EQ(info.yaw, 1.0);
  EXPECT_DOUBLE_EQ(info.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(info.free_thresh, 0.196);
  EXPECT_FALSE(info.negate);
  EXPECT_EQ(info.mode, Nav2Mode::kTrinary);
}

TEST(Nav2Occupancy, PngTestmapMatchesNav2sExpectedGrid) {
  const auto info = read_nav2_yaml(test::test_data("nav2/testmap.yaml"));
  const auto grid = load_nav2_occupancy(info);
  EXPECT_DOUBLE_EQ(grid.geometry().resolution, 0.1);
  EXPECT_EQ(grid.geometry().origin, (Vec2{2.0, 3.0}));
  expect_grid(grid,
              read_expected_csv(test::test_data("nav2/testmap_expected_occupancy_rosorder.csv")));
}

TEST(Nav2Occupancy, PgmTestmapMatchesNav2sExpectedGrid) {
  TempDir dir;
  test::write_bytes(dir / "pgm.yaml",
                    "image: " + test::test_data("nav2/testmap.pgm").string() +
                        "\nresolution: 0.1\norigin: [2.0, 3.0, 1.0]\noccupied_thresh: 0.65\n"
                        "free_thresh: 0.196\nnegate: 0\nmode: \"trinary\"\n");
  const auto grid = load_nav2_occupancy(read_nav2_yaml(dir / "pgm.yaml"));
  expect_grid(grid,
              read_expected_csv(test::test_data("nav2/testmap_expected_occupancy_rosorder.csv")));
}

// ---- pixel semantics -------------------------------------------------------------------------

TEST(Nav2Occupancy, ImageRowsAreFlippedSoRowZeroIsTheBottom) {
  TempDir dir;
  const auto grid = occupancy_of(dir, "m.pgm", "P5\n1 2\n255\n" + bytes({0, 254}), kTrinary);
  EXPECT_EQ(grid(0, 0), 0);    // bottom image row: white, free
  EXPECT_EQ(grid(0, 1), 100);  // top image row: black, occupied
}

TEST(Nav2Occupancy, TrinaryThresholdsAreInclusive) {
  TempDir dir;
  // With occupied_thresh 1.0 and free_thresh 0.0 only >= and <= can classify black and white;
  // ROS 1's strict comparisons would leave both unknown.
  const auto grid = occupancy_of(dir, "m.pgm", pgm_row({0, 255, 128}),
                                 "negate: 0\noccupied_thresh: 1.0\nfree_thresh: 0.0\n");
  EXPECT_EQ(row_values(grid), (std::vector<int>{100, 0, -1}));
}

TEST(Nav2Occupancy, Grey205IsFreeWithDepotThresholdsButUnknownWithTheDefault) {
  TempDir dir;
  auto grid = occupancy_of(dir, "m.pgm", pgm_row({205}),
                           "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n");
  EXPECT_EQ(grid(0, 0), 0);
  grid = occupancy_of(dir, "m.pgm", pgm_row({205}), kTrinary);
  EXPECT_EQ(grid(0, 0), -1);
}

TEST(Nav2Occupancy, NegateMakesBlackFree) {
  TempDir dir;
  for (const std::string negate : {"1", "true"}) {
    const auto grid =
        occupancy_of(dir, "m.pgm", pgm_row({0, 255}),
                     "negate: " + negate + "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    EXPECT_EQ(row_values(grid), (std::vector<int>{0, 100})) << "negate: " << negate;
  }
}

TEST(Nav2Occupancy, ScaleRoundsToNearestBetweenTheThresholds) {
  TempDir dir;
  // occ = 1 - g/255: 179 -> 29.8 -> 30 (ROS 1's 99x truncation gave 29), 127 -> 50.2 -> 50.
  auto grid = occupancy_of(dir, "m.pgm", pgm_row({0, 127, 179, 191, 205, 254, 255}), kScale01);
  EXPECT_EQ(row_values(grid), (std::vector<int>{100, 50, 30, 25, 20, 0, 0}));
  // Between 0.196 and 0.65 the scale stretches: g = 100 -> (0.6078 - 0.196) / 0.454 -> 91.
  grid = occupancy_of(dir, "m.pgm", pgm_row({100, 179, 30}),
                      "mode: Scale\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(row_values(grid), (std::vector<int>{91, 22, 100}));
}

TEST(Nav2Occupancy, AnyAlphaBelowOpaqueIsUnknownInTrinaryAndScale) {
  TempDir dir;
  test::PngSpec ga{4, 1, 8, 4, {bytes({0, 255, 0, 128, 254, 0, 254, 255})}, {}, {}};
  const std::string png = test::encode_test_png(ga);
  EXPECT_EQ(row_values(occupancy_of(dir, "a.png", png, kTrinary)),
            (std::vector<int>{100, -1, -1, 0}));
  EXPECT_EQ(row_values(occupancy_of(dir, "a.png", png, kScale01)),
            (std::vector<int>{100, -1, -1, 0}));
  // Raw mode reads the grey value only.
  EXPECT_EQ(row_values(occupancy_of(dir, "a.png", png, "mode: raw\n" + kTrinary)),
            (std::vector<int>{0, 0, -1, -1}));
}

TEST(Nav2Occupancy, RawKeepsZeroToHundredAndIgnoresNegate) {
  TempDir dir;
  const std::string pgm = pgm_row({0, 50, 100, 101, 127, 128, 200, 255});
  const std::vector<int> expected = {0, 50, 100, -1, -1, -1, -1, -1};
  EXPECT_EQ(row_values(occupancy_of(dir, "m.pgm", pgm, "mode: raw\n" + kTrinary)), expected);
  EXPECT_EQ(
      row_values(occupancy_of(dir, "m.pgm", pgm,
                              "mode: RAW\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")),
      expected);
}

TEST(Nav2Occupancy, ColourIsLumaNotTheChannelMean) {
  TempDir dir;
  // Green (0,255,0) has luma 0.587 * 255 = 149.7 -> 149 (cut to 8 bits), occ 0.416: unknown; the
  // plain mean 85 would read occupied. Blue: luma 29, occupied. Red: luma 76, occupied.
  test::PngSpec rgb{3, 1, 8, 2, {bytes({0, 255, 0, 0, 0, 255, 255, 0, 0})}, {}, {}};
  const std::string png = test::encode_test_png(rgb);
  EXPECT_EQ(row_values(occupancy_of(dir, "c.png", png, kTrinary)),
            (std::vector<int>{-1, 100, 100}));
  EXPECT_EQ(row_values(occupancy_of(dir, "c.png", png, kScale01)), (std::vector<int>{42, 89, 70}));
}

TEST(Nav2Occupancy, SixteenBitSamplesAreCutToEightBits) {
  TempDir dir;
  // 32767 / 257 = 127.5 -> 127 -> occ 0.502 -> 50 in a 0..1 scale.
  const auto grid =
      occupancy_of(dir, "m.pgm", "P5 2 1 65535\n" + bytes({0x7f, 0xff, 0xff, 0xff}), kScale01);
  EXPECT_EQ(row_values(grid), (std::vector<int>{50, 0}));
}

TEST(Nav2Occupancy, ToFitnessMapsFreeOccupiedGradedAndUnknown) {
  GridGeometry g;
  g.nx = 5;
  g.ny = 1;
  Field<std::int8_t> occ(g, std::vector<std::int8_t>{0, 100, 25, -1, -7});
  const FitnessMap p = occupancy_to_fitness(occ, 0.5);
  EXPECT_DOUBLE_EQ(p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(p(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(p(2, 0), 0.75);
  EXPECT_DOUBLE_EQ(p(3, 0), 0.5);
  EXPECT_DOUBLE_EQ(p(4, 0), 0.5);
  EXPECT_DOUBLE_EQ(occupancy_to_fitness(occ, 0.0)(3, 0), 0.0);
}

// ---- YAML errors -----------------------------------------------------------------------------

TEST(Nav2Yaml, MalformedFilesNameTheFileAndKey) {
  TempDir dir;
  const std::string base = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n" + kTrinary;
  const auto check = [&](const std::string& text, ErrorCode code, std::vector<std::string> parts) {
    test::write_bytes(dir / "bad.yaml", text);
    parts.push_back("bad.yaml");
    expect_error([&] { read_nav2_yaml(dir / "bad.yaml"); }, code, parts);
  };
  check("resolution: 0.05\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kFormat, {"'image'"});
  check("image: m.pgm\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kFormat, {"'resolution'"});
  check("image: m.pgm\nresolution: 0.05\n" + kTrinary, ErrorCode::kFormat, {"'origin'"});
  check("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\nfree_thresh: 0.2\n",
        ErrorCode::kFormat, {"'occupied_thresh'"});
  check(
      "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\n",
      ErrorCode::kFormat, {"'negate'"});
  check("image: \nresolution: 0.05\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kFormat,
        {"'image'", ":1:"});
  check("image: \"\"\nresolution: 0.05\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kFormat,
        {"'image'", "empty"});
  check("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kFormat,
        {"'resolution'", "a number", "'fine'", ":2:"});
  check("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kInvalidMap,
        {"'resolution'", "positive"});
  check("image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\n" + kTrinary, ErrorCode::kInvalidMap,
        {"'resolution'"});
  check("image: m.pgm\nresolution: 1\norigin: [0, 0]\n" + kTrinary, ErrorCode::kFormat,
        {"'origin'", "3 elements", "not 2"});
  check("image: m.pgm\nresolution: 1\norigin: 5\n" + kTrinary, ErrorCode::kFormat, {"'origin'"});
  check("image: m.pgm\nresolution: 1\norigin: [a, 0, 0]\n" + kTrinary, ErrorCode::kFormat,
        {"'origin'"});
  check(base + "mode: fancy\n", ErrorCode::kFormat, {"'mode'", "fancy", "trinary, scale or raw"});
  check(base + "mode: [scale]\n", ErrorCode::kFormat, {"'mode'"});
  check(
      "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: maybe\noccupied_thresh: 0.6\n"
      "free_thresh: 0.2\n",
      ErrorCode::kFormat, {"'negate'", "maybe"});
  check(
      "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: high\n"
      "free_thresh: 0.2\n",
      ErrorCode::kFormat, {"'occupied_thresh'"});
  check("image: [m.pgm\nresolution: 1\n", ErrorCode::kFormat, {"invalid YAML"});
  check("- image\n- resolution\n", ErrorCode::kFormat, {"mapping"});
  check("", ErrorCode::kFormat, {"mapping"});
  expect_error([&] { read_nav2_yaml(dir / "absent.yaml"); }, ErrorCode::kIo, {"absent.yaml"});
}

// Issue 14: thresholds nav2's own map saver refuses (free < 0, occupied > 1, free >= occupied) and
// an image name with a NUL byte; negate follows nav2's loader (an int, non-zero = true, or a bool).
TEST(Nav2Yaml, RefusesNonsenseThresholdsAndNulNames) {
  TempDir dir;
  const std::string head = "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n";
  const auto check = [&](const std::string& text, std::vector<std::string> parts) {
    test::write_bytes(dir / "bad.yaml", text);
    parts.push_back("bad.yaml");
    expect_error([&] { read_nav2_yaml(dir / "bad.yaml"); }, ErrorCode::kFormat, parts);
  };
  check(head + "occupied_thresh: 2\nfree_thresh: 0.2\n", {"'occupied_thresh'", "[0, 1]", "got 2"});
  check(head + "occupied_thresh: 0.6\nfree_thresh: -0.1\n", {"'free_thresh'", "[0, 1]"});
  check(head + "occupied_thresh: -0.5\nfree_thresh: -0.6\n", {"thresh'", "[0, 1]"});
  check(head + "occupied_thresh: 0.3\nfree_thresh: 0.6\n",
        {"'free_thresh' (0.6) must be below 'occupied_thresh' (0.3)"});
  check(head + "occupied_thresh: 0.5\nfree_thresh: 0.5\n", {"must be below"});
  check("image: \"m\\0x.pgm\"\nresolution: 1\norigin: [0, 0, 0]\n" + kTrinary,
        {"'image'", "NUL", ":1:"});
  // As nav2's loadMapYaml: negate is read as an int (non-zero = true), else as a bool.
  for (const auto& [text, negate] : std::vector<std::pair<std::string, bool>>{
           {"7", true}, {"-1", true}, {"yes", true}, {"0", false}, {"false", false}}) {
    test::write_bytes(dir / "ok.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: " +
                                           text + "\noccupied_thresh: 0.65\nfree_thresh: 0.25\n");
    EXPECT_EQ(read_nav2_yaml(dir / "ok.yaml").negate, negate) << text;
  }
}

TEST(Nav2Yaml, MissingOrBrokenImageFailsWhenLoading) {
  TempDir dir;
  test::write_bytes(dir / "map.yaml",
                    "image: gone.pgm\nresolution: 1\norigin: [0, 0, 0]\n" + kTrinary);
  const auto info = read_nav2_yaml(dir / "map.yaml");
  expect_error([&] { load_nav2_occupancy(info); }, ErrorCode::kIo, {"gone.pgm"});
  test::write_bytes(dir / "gone.pgm", "P5\n4 4\n255\n\x01");
  expect_error([&] { load_nav2_occupancy(info); }, ErrorCode::kFormat, {"gone.pgm", "truncated"});
}

// ---- the real nav2 maps of the shared data ---------------------------------------------------

struct RealMap {
  const char* yaml;
  int width;
  int height;
  Nav2Mode mode;
};

TEST(Nav2RealMaps, LoadWithTheirImageSizesAndValidValues) {
  GHPF_REQUIRE_SHARED("nav2/nav2_bringup_maps/depot.yaml");
  const RealMap maps[] = {
      {"nav2_bringup_maps/depot.yaml", 604, 307, Nav2Mode::kTrinary},
      {"nav2_bringup_maps/depot_keepout.yaml", 604, 307, Nav2Mode::kTrinary},
      {"nav2_bringup_maps/depot_speed.yaml", 604, 307, Nav2Mode::kScale},
      {"nav2_bringup_maps/tb3_sandbox.yaml", 384, 384, Nav2Mode::kTrinary},
      {"nav2_system_tests_maps/map_circular.yaml", 384, 384, Nav2Mode::kTrinary},
      {"nav2_system_tests_maps/speed_mask.yaml", 384, 384, Nav2Mode::kScale},
      {"nav2_costmap_2d_test_map/TenByTen.yaml", 10, 10, Nav2Mode::kTrinary},
      {"tools_smoother_benchmarking_maps/smoothers_world.yaml", 300, 300, Nav2Mode::kTrinary},
  };
  for (const RealMap& m : maps) {
    SCOPED_TRACE(m.yaml);
    const auto yaml = test::shared_data(std::string("nav2/") + m.yaml);
    const Nav2MapInfo info = read_nav2_yaml(yaml);
    EXPECT_EQ(info.mode, m.mode);
    const auto grid = load_nav2_occupancy(info);
    EXPECT_EQ(grid.nx(), m.width);
    EXPECT_EQ(grid.ny(), m.height);
    for (const std::int8_t v : grid.storage()) {
      ASSERT_TRUE(v == -1 || (v >= 0 && v <= 100)) << int{v};
      if (m.mode == Nav2Mode::kTrinary) {
        ASSERT_TRUE(v == -1 || v == 0 || v == 100) << int{v};
      }
    }
    const LoadedMap loaded = load_map(yaml);
    EXPECT_EQ(loaded.kind, "nav2");
    EXPECT_EQ(loaded.fitness.nx(), m.width);
  }
}

// Pixel by pixel: grey 205 ("unknown" when saved) is free in depot (free_thresh 0.25) and
// unknown in tb3_sandbox (0.196); depot_speed's greys scale with occupied 1.0, free 0.0.
TEST(Nav2RealMaps, PixelValuesMapAsNav2Does) {
  GHPF_REQUIRE_SHARED("nav2/nav2_bringup_maps/depot_speed.yaml");
  const auto check = [](const char* name, const std::map<int, int>& expected) {
    SCOPED_TRACE(name);
    const auto info = read_nav2_yaml(test::shared_data(std::string("nav2/") + name));
    const Image image = read_image(info.image);
    const auto grid = load_nav2_occupancy(info);
    std::set<int> seen;
    for (int row = 0; row < image.height; ++row) {
      for (int i = 0; i < image.width; ++i) {
        const int pixel = image.samples[static_cast<std::size_t>(row) * image.width + i];
        ASSERT_EQ(expected.count(pixel), 1u) << "unexpected grey " << pixel;
        ASSERT_EQ(grid(i, image.height - 1 - row), expected.at(pixel)) << "grey " << pixel;
        seen.insert(pixel);
      }
    }
    EXPECT_EQ(seen.size(), expected.size());
  };
  check("nav2_bringup_maps/depot.yaml", {{0, 100}, {205, 0}, {254, 0}});
  check("nav2_bringup_maps/tb3_sandbox.yaml", {{0, 100}, {205, -1}, {254, 0}});
  check("nav2_bringup_maps/depot_speed.yaml",
        {{0, 100}, {127, 50}, {191, 25}, {205, 20}, {254, 0}});
  check("nav2_costmap_2d_test_map/TenByTen.yaml",
        {{0, 100}, {26, 100}, {51, 100}, {179, -1}, {255, 0}});
}

}  // namespace
}  // namespace ghpf::io
