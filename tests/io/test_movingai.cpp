// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/movingai.hpp"

#include <gtest/gtest.h>

#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

const std::string kHeader = "type octile\nheight 2\nwidth 4\nmap\n";

TEST(MovingAiMap, LegendAndRowFlip) {
  TempDir dir;
  test::write_bytes(dir / "m.map", kHeader + ".G@T\nSWO.\n");
  const FitnessMap p = read_movingai_map(dir / "m.map");
  ASSERT_EQ(p.nx(), 4);
  ASSERT_EQ(p.ny(), 2);
  EXPECT_DOUBLE_EQ(p.geometry().resolution, 1.0);
  EXPECT_EQ(p.geometry().origin, (Vec2{0.0, 0.0}));
  // File row 0 (the top) is field row 1 (north).
  const std::vector<double> north = {1, 1, 0, 0};
  const std::vector<double> south = {1, 0, 0, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(p(i, 1), north[i]) << i;
    EXPECT_DOUBLE_EQ(p(i, 0), south[i]) << i;
  }
}

TEST(MovingAiMap, ToleratesCrlfAndTrailingBlankLines) {
  TempDir dir;
  test::write_bytes(dir / "m.map", "type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n\r\n");
  const FitnessMap p = read_movingai_map(dir / "m.map");
  EXPECT_DOUBLE_EQ(p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(p(1, 0), 0.0);
}

TEST(MovingAiMap, MalformedFilesNameTheLine) {
  TempDir dir;
  const auto check = [&](const std::string& text, ErrorCode code, std::vector<std::string> parts) {
    test::write_bytes(dir / "bad.map", text);
    parts.push_back("bad.map");
    expect_error([&] { read_movingai_map(dir / "bad.map"); }, code, parts);
  };
  check(kHeader + "....\n...\n", ErrorCode::kFormat, {":6:", "3 characters", "width 4"});
  check(kHeader + "....\n.....\n", ErrorCode::kFormat, {":6:", "5 characters"});
  check(kHeader + "..x.\n....\n", ErrorCode::kFormat, {":5:", "'x'", "column 3"});
  check(kHeader + "....\n", ErrorCode::kFormat, {"truncated", "height 2", "only 1"});
  check(kHeader + "....\n....\n....\n", ErrorCode::kFormat, {":7:", "more rows"});
  check("type octile\nwidth 4\nmap\n....\n", ErrorCode::kFormat, {"'height'"});
  check("type tile\nheight 1\nwidth 1\nmap\n.\n", ErrorCode::kFormat, {":1:", "tile"});
  check("height 1\nwidth 1\nmap\n.\n", ErrorCode::kFormat, {"'type octile'"});
  check("type octile\nheight two\nwidth 1\nmap\n.\n", ErrorCode::kFormat, {":2:", "'two'"});
  check("type octile\nheight 0\nwidth 1\nmap\n", ErrorCode::kFormat, {"positive"});
  check("type octile\nheight 1\nwidth 1\n", ErrorCode::kFormat, {"no 'map' line"});
  check("type octile\nheight 1\ndepth 1\nmap\n.\n", ErrorCode::kFormat, {":3:", "'depth'"});
  check("type octile\nheight 100000000\nwidth 100000000\nmap\n", ErrorCode::kTooLarge, {});
  check("", ErrorCode::kFormat, {"no 'map' line"});
  expect_error([&] { read_movingai_map(dir / "none.map"); }, ErrorCode::kIo, {"none.map"});
}

TEST(MovingAiScen, ParsesTabAndSpaceVersions) {
  TempDir dir;
  test::write_bytes(dir / "a.scen",
                    "version 1\n0\tmaps/my map.map\t4\t2\t1\t0\t3\t1\t3.41421356\n");
  auto entries = read_movingai_scen(dir / "a.scen");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].map, "maps/my map.map");
  EXPECT_EQ(entries[0].width, 4);
  EXPECT_EQ(entries[0].height, 2);
  EXPECT_DOUBLE_EQ(entries[0].optimal_length, 3.41421356);
  EXPECT_EQ(scenario_start_cell(entries[0]), (CellIndex{1, 1}));  // y = 0 is the top row
  EXPECT_EQ(scenario_goal_cell(entries[0]), (CellIndex{3, 0}));

  test::write_bytes(dir / "b.scen", "version 1.0\r\n7 x.map 10 20 0 19 9 0 12.50\r\n\r\n");
  entries = read_movingai_scen(dir / "b.scen");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].bucket, 7);
  EXPECT_EQ(scenario_start_cell(entries[0]), (CellIndex{0, 0}));
  EXPECT_EQ(scenario_goal_cell(entries[0]), (CellIndex{9, 19}));
}

TEST(MovingAiScen, MalformedFilesNameTheLine) {
  TempDir dir;
  const auto check = [&](const std::string& text, std::vector<std::string> parts) {
    test::write_bytes(dir / "bad.scen", text);
    parts.push_back("bad.scen");
    expect_error([&] { read_movingai_scen(dir / "bad.scen"); }, ErrorCode::kFormat, parts);
  };
  check("", {"empty"});
  check("version 2\n", {":1:", "version 2"});
  check("0\tm.map\t4\t2\t1\t0\t3\t1\t3\n", {":1:", "version"});
  check("version 1\n0\tm.map\t4\t2\t1\t0\t3\t1\n", {":2:", "9 fields", "found 8"});
  check("version 1\n0\tm.map\t4\t2\tone\t0\t3\t1\t3\n", {":2:", "start_x", "'one'"});
  check("version 1\n0\tm.map\t4\t2\t1\t0\t3\t1\tfar\n", {":2:", "optimal_length"});
  check("version 1\n0\tm.map\t4\t2\t4\t0\t3\t1\t3\n", {":2:", "outside"});
  check("version 1.0\n0 m.map 4 2 1 2 3 1 3\n", {":2:", "outside"});
}

// Every scenario file of the shared data parses, and its starts and goals are passable cells
// of its map once y is counted from the south.
TEST(MovingAiShared, ScenarioStartsAndGoalsArePassable) {
  GHPF_REQUIRE_SHARED("movingai/scenarios/dao/arena.map.scen");
  const struct {
    const char* scen;
    const char* map;
    std::size_t min_entries;
  } cases[] = {
      {"scenarios/dao/arena.map.scen", "maps/dao/arena.map", 100},
      {"scenarios/dao/den312d.map.scen", "maps/dao/den312d.map", 100},
      {"scenarios/bg512/AR0011SR.map.scen", "maps/bg512/AR0011SR.map", 1000},
      {"scenarios/cities/Berlin_0_256.map.scen", "maps/cities/Berlin_0_256.map", 900},
      {"scenarios/mazes/maze512-1-0.map.scen", "maps/mazes/maze512-1-0.map", 10000},
      {"scenarios/random/random512-10-0.map.scen", "maps/random/random512-10-0.map", 1000},
      {"scenarios/rooms/8room_000.map.scen", "maps/rooms/8room_000.map", 1000},
      {"mapf/scen-even/empty-32-32-even-1.scen", "mapf/maps/empty-32-32.map", 500},
      {"mapf/scen-random/den312d-random-1.scen", "mapf/maps/den312d.map", 10},
      {"mapf/scen-random/warehouse-10-20-10-2-1-random-1.scen",
       "mapf/maps/warehouse-10-20-10-2-1.map", 10},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scen);
    const std::string base = "movingai/";
    const FitnessMap p = read_movingai_map(test::shared_data(base + c.map));
    const auto entries = read_movingai_scen(test::shared_data(base + c.scen));
    EXPECT_GE(entries.size(), c.min_entries);
    for (const ScenarioEntry& e : entries) {
      ASSERT_EQ(e.width, p.nx());
      ASSERT_EQ(e.height, p.ny());
      const CellIndex s = scenario_start_cell(e);
      const CellIndex g = scenario_goal_cell(e);
      ASSERT_TRUE(p.geometry().contains(s) && p.geometry().contains(g));
      ASSERT_DOUBLE_EQ(p[s], 1.0) << "start (" << e.start_x << ", " << e.start_y << ")";
      ASSERT_DOUBLE_EQ(p[g], 1.0) << "goal (" << e.goal_x << ", " << e.goal_y << ")";
    }
  }
}

TEST(MovingAiShared, ArenaFirstEntriesAsPrinted) {
  GHPF_REQUIRE_SHARED("movingai/scenarios/dao/arena.map.scen");
  const auto entries =
      read_movingai_scen(test::shared_data("movingai/scenarios/dao/arena.map.scen"));
  ASSERT_GE(entries.size(), 1u);
  // "0	maps/dao/arena.map	49	49	1	11	1	12	1"
  EXPECT_EQ(entries[0].bucket, 0);
  EXPECT_EQ(entries[0].map, "maps/dao/arena.map");
  EXPECT_EQ(entries[0].start_x, 1);
  EXPECT_EQ(entries[0].start_y, 11);
  EXPECT_EQ(entries[0].goal_y, 12);
  EXPECT_DOUBLE_EQ(entries[0].optimal_length, 1.0);
  EXPECT_EQ(scenario_start_cell(entries[0]), (CellIndex{1, 37}));
  const auto ar =
      read_movingai_scen(test::shared_data("movingai/scenarios/bg512/AR0011SR.map.scen"));
  // "61 maps/bgmaps/AR0011SR.map 512 512 210 395 87 201 244.95"
  EXPECT_EQ(ar[0].bucket, 61);
  EXPECT_EQ(ar[0].map, "maps/bgmaps/AR0011SR.map");
  EXPECT_EQ(ar[0].goal_x, 87);
  EXPECT_DOUBLE_EQ(ar[0].optimal_length, 244.95);
}

}  // namespace
}  // namespace ghpf::io
