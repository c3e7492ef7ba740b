// SPDX-License-Identifier: Apache-2.0
// Reading paths back in both formats, and refusing malformed ones.
#include <gtest/gtest.h>

#include <vector>

#include "ghpf/io/path_io.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

const std::vector<Vec2> kPath{{0.1, -2.5}, {1.0 / 3.0, 4e-9}, {12345.678, 9.0}};

TEST(ReadPath, RoundTripsBothFormatsExactly) {
  TempDir dir;
  write_path(dir / "p.json", kPath);
  write_path(dir / "p.csv", kPath);
  EXPECT_EQ(read_path(dir / "p.json"), kPath);
  EXPECT_EQ(read_path(dir / "p.csv"), kPath);
}

TEST(ReadPath, RefusesMalformedFiles) {
  TempDir dir;
  test::write_bytes(dir / "bad.csv", "x,y\n1,2\n3;4\n");
  expect_error([&] { read_path(dir / "bad.csv"); }, ErrorCode::kFormat, {"bad.csv:3", "3;4"});
  test::write_bytes(dir / "bad.json", R"({"poses": [{"pose": {"position": {"x": 1}}}]})");
  expect_error([&] { read_path(dir / "bad.json"); }, ErrorCode::kFormat,
               {"poses[0].pose.position.y"});
  test::write_bytes(dir / "schema.json", R"({"schema": "other/1", "poses": []})");
  expect_error([&] { read_path(dir / "schema.json"); }, ErrorCode::kFormat, {"schema"});
  test::write_bytes(dir / "empty.csv", "x,y\n");
  expect_error([&] { read_path(dir / "empty.csv"); }, ErrorCode::kFormat, {"no points"});
  expect_error([&] { read_path(dir / "p.txt"); }, ErrorCode::kUsage, {".txt"});
  expect_error([&] { read_path(dir / "missing.json"); }, ErrorCode::kIo, {"missing.json"});
}

}  // namespace
}  // namespace ghpf::io
