// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/path_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using nlohmann::json;
using test::expect_error;
using test::TempDir;

double yaw_of(const json& pose) {
  const json& q = pose["pose"]["orientation"];
  EXPECT_DOUBLE_EQ(q["x"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(q["y"].get<double>(), 0.0);
  const double z = q["z"].get<double>();
  const double w = q["w"].get<double>();
  EXPECT_NEAR(z * z + w * w, 1.0, 1e-12);
  return 2.0 * std::atan2(z, w);
}

TEST(PathJson, NavMsgsPathShapeWithHeadings) {
  TempDir dir;
  const std::vector<Vec2> points = {{0, 0}, {1, 0}, {1, 2}, {0.5, 2.5}};
  write_path_json(dir / "p.json", points, "odom");
  const json doc = json::parse(test::read_bytes(dir / "p.json"));
  EXPECT_EQ(doc["schema"], "ghpf.path/1");
  EXPECT_EQ(doc["header"]["frame_id"], "odom");
  ASSERT_EQ(doc["poses"].size(), 4u);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const json& pose = doc["poses"][k];
    EXPECT_EQ(pose["header"]["frame_id"], "odom");
    EXPECT_EQ(pose["pose"]["position"]["x"].get<double>(), points[k].x);
    EXPECT_EQ(pose["pose"]["position"]["y"].get<double>(), points[k].y);
    EXPECT_EQ(pose["pose"]["position"]["z"].get<double>(), 0.0);
  }
  EXPECT_NEAR(yaw_of(doc["poses"][0]), 0.0, 1e-12);
  EXPECT_NEAR(yaw_of(doc["poses"][1]), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(yaw_of(doc["poses"][2]), 3 * std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(yaw_of(doc["poses"][3]), 3 * std::numbers::pi / 4, 1e-12);  // keeps the last heading
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(PathJson, RepeatedPointsKeepAHeadingAndDegenerateCasesWork) {
  TempDir dir;
  write_path_json(dir / "p.json", std::vector<Vec2>{{0, 0}, {0, 0}, {0, 1}, {0, 1}});
  json doc = json::parse(test::read_bytes(dir / "p.json"));
  EXPECT_EQ(doc["header"]["frame_id"], "map");
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(yaw_of(doc["poses"][k]), std::numbers::pi / 2, 1e-12);

  write_path_json(dir / "one.json", std::vector<Vec2>{{3, 4}});
  doc = json::parse(test::read_bytes(dir / "one.json"));
  ASSERT_EQ(doc["poses"].size(), 1u);
  EXPECT_NEAR(yaw_of(doc["poses"][0]), 0.0, 1e-12);

  write_path_json(dir / "none.json", std::vector<Vec2>{});
  doc = json::parse(test::read_bytes(dir / "none.json"));
  EXPECT_TRUE(doc["poses"].is_array());
  EXPECT_TRUE(doc["poses"].empty());
}

TEST(PathCsv, HeaderThenExactCoordinates) {
  TempDir dir;
  const std::vector<Vec2> points = {{0.1, -2.0 / 3.0}, {123456.789012345, 1e-9}};
  write_path_csv(dir / "p.csv", points);
  std::istringstream in(test::read_bytes(dir / "p.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y");
  for (const Vec2& p : points) {
    ASSERT_TRUE(std::getline(in, line));
    const auto comma = line.find(',');
    ASSERT_NE(comma, std::string::npos);
    // Read back bit for bit: the text carries every digit the double needs.
    EXPECT_EQ(std::strtod(line.substr(0, comma).c_str(), nullptr), p.x) << line;
    EXPECT_EQ(std::strtod(line.substr(comma + 1).c_str(), nullptr), p.y) << line;
  }
  EXPECT_FALSE(std::getline(in, line));
}

TEST(WritePath, ChoosesByExtension) {
  TempDir dir;
  const std::vector<Vec2> points = {{0, 0}, {1, 1}};
  write_path(dir / "a.JSON", points, "map");
  EXPECT_EQ(json::parse(test::read_bytes(dir / "a.JSON"))["schema"], "ghpf.path/1");
  write_path(dir / "a.csv", points);
  EXPECT_EQ(test::read_bytes(dir / "a.csv").substr(0, 4), "x,y\n");
  expect_error([&] { write_path(dir / "a.txt", points); }, ErrorCode::kUsage, {"a.txt", ".txt"});
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
}

}  // namespace
}  // namespace ghpf::io
