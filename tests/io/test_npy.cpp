// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/npy.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

// An .npy file built by hand: magic, version, length field, dict, then raw data.
std::string npy_file(int major, const std::string& dict, const std::string& data) {
  std::string out = "\x93NUMPY";
  out.push_back(static_cast<char>(major));
  out.push_back('\0');
  const std::size_t len = dict.size();
  const int len_bytes = major == 1 ? 2 : 4;
  for (int b = 0; b < len_bytes; ++b) out.push_back(static_cast<char>((len >> (8 * b)) & 0xff));
  return out + dict + data;
}

template <class T>
std::string raw(std::initializer_list<T> values) {
  std::string out;
  for (T v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // the test host is little-endian, like the files
    out.append(b, sizeof(T));
  }
  return out;
}

std::string dict(const std::string& descr, const std::string& shape,
                 const std::string& fortran = "False") {
  return "{'descr': '" + descr + "', 'fortran_order': " + fortran + ", 'shape': " + shape + ", }\n";
}

TEST(Npy, WriteThenReadRoundTripsValuesAndShape) {
  TempDir dir;
  const std::vector<double> values = {0.0, -1.5, 1e-300, 3.141592653589793, 1e300, 42.0};
  for (const auto& shape : std::vector<std::vector<std::size_t>>{{6}, {2, 3}, {1, 2, 3}}) {
    write_npy(dir / "a.npy", values, shape);
    const NpyArray a = read_npy(dir / "a.npy");
    EXPECT_EQ(a.shape, shape);
    EXPECT_EQ(a.data, values);
  }
  write_npy(dir / "empty.npy", {}, {0, 4});
  EXPECT_EQ(read_npy(dir / "empty.npy").shape, (std::vector<std::size_t>{0, 4}));
}

TEST(Npy, WrittenHeaderIsWhatNumpyWrites) {
  TempDir dir;
  write_npy(dir / "a.npy", {1, 2, 3, 4, 5, 6}, {2, 3});
  const std::string bytes = test::read_bytes(dir / "a.npy");
  ASSERT_GE(bytes.size(), 64u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t len = static_cast<unsigned char>(bytes[8]) |
                          (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  EXPECT_EQ((10 + len) % 64, 0u);
  EXPECT_EQ(bytes.size(), 10 + len + 6 * 8);
  const std::string header = bytes.substr(10, len);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(header.substr(0, header.find('}') + 1),
            "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }");
  write_npy(dir / "b.npy", {1, 2}, {2});
  EXPECT_NE(test::read_bytes(dir / "b.npy").find("'shape': (2,), }"), std::string::npos);
  expect_error([&] { write_npy(dir / "c.npy", {1, 2, 3}, {2, 2}); }, ErrorCode::kInternal);
  EXPECT_FALSE(std::filesystem::exists(dir / "c.npy"));
}

TEST(Npy, ReadsEveryVersionAndSupportedDtype) {
  TempDir dir;
  const auto read_one = [&](int major, const std::string& d, const std::string& data) {
    test::write_bytes(dir / "x.npy", npy_file(major, d, data));
    return read_npy(dir / "x.npy");
  };
  EXPECT_EQ(read_one(1, dict("<f8", "(2,)"), raw<double>({0.25, -8})).data,
            (std::vector<double>{0.25, -8}));
  EXPECT_EQ(read_one(2, dict("<f4", "(1, 2)"), raw<float>({0.5f, 2.0f})).data,
            (std::vector<double>{0.5, 2.0}));
  EXPECT_EQ(read_one(3, dict("|u1", "(3,)"), raw<std::uint8_t>({0, 7, 255})).data,
            (std::vector<double>{0, 7, 255}));
  EXPECT_EQ(read_one(1, dict("<u2", "(2,)"), raw<std::uint16_t>({1, 65535})).data,
            (std::vector<double>{1, 65535}));
  EXPECT_EQ(read_one(1, dict("<i2", "(2,)"), raw<std::int16_t>({-300, 300})).data,
            (std::vector<double>{-300, 300}));
  // Double quotes, no trailing comma, keys in another order, no padding.
  const NpyArray a = read_one(
      1, "{\"shape\": (2, 1), \"fortran_order\": False, \"descr\": \"<f8\"}", raw<double>({1, 2}));
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{2, 1}));
  EXPECT_EQ(read_one(1, dict("<f8", "()"), raw<double>({7})).data, (std::vector<double>{7}));
}

TEST(Npy, MalformedFilesAreFormatErrorsNamingTheFile) {
  TempDir dir;
  const std::string f8x4 = raw<double>({1, 2, 3, 4});
  const auto check = [&](const std::string& bytes, std::vector<std::string> parts,
                         ErrorCode code = ErrorCode::kFormat) {
    test::write_bytes(dir / "bad.npy", bytes);
    parts.push_back("bad.npy");
    expect_error([&] { read_npy(dir / "bad.npy"); }, code, parts);
  };
  check("", {"truncated"});
  check(std::string("\x93NUMPX\x01\x00\x00\x00", 10), {"bad magic"});
  check("PK\x03\x04 not an npy at all", {"bad magic"});
  check(npy_file(4, dict("<f8", "(4,)"), f8x4), {"version 4.0"});
  check(npy_file(1, dict("<f8", "(4,)"), f8x4).substr(0, 20), {"truncated", "header"});
  check(npy_file(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (4,)", f8x4),
        {"header dict"});
  check(npy_file(1, "{'descr': '<f8', 'fortran_order': Nope, 'shape': (4,), }", f8x4),
        {"header dict"});
  check(npy_file(1, "{'descr': '<f8', 'shape': (4,), }", f8x4), {"'fortran_order'"});
  check(npy_file(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (4,), 'x': 'y'}", f8x4),
        {"unexpected key 'x'"});
  check(npy_file(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (4, -1), }", f8x4),
        {"header dict"});
  check(npy_file(1, "{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (4,), }", f8x4),
        {"header dict"});
  check(npy_file(1, dict("<c16", "(2,)"), f8x4), {"'<c16'", "not supported"});
  check(npy_file(1, dict(">f8", "(4,)"), f8x4), {"'>f8'", "big-endian"});
  check(npy_file(1, dict("<f8", "(2, 2)", "True"), f8x4), {"Fortran order"});
  check(npy_file(1, dict("<f8", "(5,)"), f8x4), {"truncated", "(5)", "40", "32"});
  check(npy_file(1, dict("<f8", "(3,)"), f8x4), {"longer", "(3)", "24", "32"});
  check(npy_file(1, dict("<f8", "(99999999999, 99999999999)"), f8x4), {"absurdly"},
        ErrorCode::kTooLarge);
  std::string huge_len = npy_file(2, dict("<f8", "(4,)"), f8x4);
  huge_len[8] = huge_len[9] = huge_len[10] = huge_len[11] = '\x7f';
  check(huge_len, {"header length"});
  expect_error([&] { read_npy(dir / "missing.npy"); }, ErrorCode::kIo, {"missing.npy"});
  expect_error([&] { read_npy(dir.path()); }, ErrorCode::kIo, {"is a directory"});
}

TEST(NpyFitness, NeedsATwoDimensionalArray) {
  TempDir dir;
  write_npy(dir / "v.npy", {1, 1, 1, 1}, {4});
  expect_error([&] { read_npy_fitness(dir / "v.npy"); }, ErrorCode::kFormat, {"2-D", "1 dim"});
  write_npy(dir / "v.npy", {1, 1, 1, 1}, {1, 2, 2});
  expect_error([&] { read_npy_fitness(dir / "v.npy"); }, ErrorCode::kFormat, {"2-D", "3 dim"});
  write_npy(dir / "v.npy", {}, {0, 3});
  expect_error([&] { read_npy_fitness(dir / "v.npy"); }, ErrorCode::kFormat, {"empty"});
}

TEST(NpyFitness, RowZeroIsSouthAndDefaultsWithoutASidecar) {
  TempDir dir;
  write_npy(dir / "p.npy", {0.0, 0.25, 0.5, 0.75, 1.0, 1.0}, {2, 3});
  const FitnessMap p = read_npy_fitness(dir / "p.npy");
  EXPECT_EQ(p.nx(), 3);
  EXPECT_EQ(p.ny(), 2);
  EXPECT_DOUBLE_EQ(p(1, 0), 0.25);  // a[0][1]: no flip
  EXPECT_DOUBLE_EQ(p(0, 1), 0.75);
  EXPECT_DOUBLE_EQ(p.geometry().resolution, 1.0);
  EXPECT_EQ(p.geometry().origin, (Vec2{0.0, 0.0}));
}

TEST(NpySidecar, WrittenFieldsAndReadBackGeometry) {
  TempDir dir;
  EXPECT_EQ(sidecar_path("out/V.npy"), std::filesystem::path("out/V.npy.json"));
  GridGeometry g;
  g.nx = 3;
  g.ny = 2;
  g.resolution = 0.05;
  g.origin = {-10.0, 2.5};
  write_npy(dir / "P.npy", std::vector<double>(6, 1.0), {2, 3});
  write_grid_sidecar(dir / "P.npy", g, {2, 3}, "P", "1");
  const auto doc = nlohmann::json::parse(test::read_bytes(dir / "P.npy.json"));
  EXPECT_EQ(doc["schema"], "ghpf.grid/1");
  EXPECT_DOUBLE_EQ(doc["resolution"].get<double>(), 0.05);
  EXPECT_EQ(doc["origin"], nlohmann::json::array({-10.0, 2.5}));
  EXPECT_EQ(doc["shape"], nlohmann::json::array({2, 3}));
  EXPECT_EQ(doc["layout"],
            "C order, a[j][i] (and a[j][i][k] for vectors), row j = 0 at the south edge");
  EXPECT_EQ(doc["quantity"], "P");
  EXPECT_EQ(doc["units"], "1");

  const FitnessMap p = read_npy_fitness(dir / "P.npy");
  EXPECT_DOUBLE_EQ(p.geometry().resolution, 0.05);
  EXPECT_EQ(p.geometry().origin, (Vec2{-10.0, 2.5}));
}

TEST(NpySidecar, MalformedSidecarsNameTheSidecar) {
  TempDir dir;
  write_npy(dir / "P.npy", std::vector<double>(6, 1.0), {2, 3});
  const auto check = [&](const std::string& json, ErrorCode code, std::vector<std::string> parts) {
    test::write_bytes(dir / "P.npy.json", json);
    parts.push_back("P.npy.json");
    expect_error([&] { read_npy_fitness(dir / "P.npy"); }, code, parts);
  };
  const std::string ok = R"("schema": "ghpf.grid/1", "resolution": 0.5, "origin": [0, 0])";
  check("{" + ok + R"(, "shape": [3, 2]})", ErrorCode::kFormat, {"'shape'", "[3,2]"});
  check("{" + ok, ErrorCode::kFormat, {"invalid JSON"});
  check("[1, 2]", ErrorCode::kFormat, {"object"});
  check(R"({"schema": "other/2", "resolution": 0.5, "origin": [0, 0]})", ErrorCode::kFormat,
        {"'schema'"});
  check(R"({"schema": "ghpf.grid/1", "origin": [0, 0]})", ErrorCode::kFormat, {"'resolution'"});
  check(R"({"schema": "ghpf.grid/1", "resolution": "fine", "origin": [0, 0]})", ErrorCode::kFormat,
        {"'resolution'"});
  check(R"({"schema": "ghpf.grid/1", "resolution": -2, "origin": [0, 0]})", ErrorCode::kInvalidMap,
        {"positive"});
  check(R"({"schema": "ghpf.grid/1", "resolution": 1, "origin": [0]})", ErrorCode::kFormat,
        {"'origin'"});
}

TEST(NpyShared, ReadsTheInt16TerrainArray) {
  GHPF_REQUIRE_SHARED("terrain/jacksboro_elevation_m.npy");
  const NpyArray a = read_npy(test::shared_data("terrain/jacksboro_elevation_m.npy"));
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{344, 403}));
  ASSERT_EQ(a.data.size(), 344u * 403u);
  // Elevations in metres of a Tennessee ridge: all within a plausible band.
  for (const double v : a.data) ASSERT_TRUE(v > 0.0 && v < 2000.0) << v;
}

}  // namespace
}  // namespace ghpf::io
