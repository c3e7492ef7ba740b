// SPDX-License-Identifier: Apache-2.0
// Volume files: MovingAI .3dmap/.3dscen, (nz, ny, nx) .npy, VTK structured points, 3D paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ghpf/io/movingai3d.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/io/vtk.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;
using test::write_bytes;

// The 26-connected octile distance: the lower bound the .3dscen ratio column divides by.
double octile_3d(VoxelIndex a, VoxelIndex b) {
  double d[3] = {std::abs(double(a.i - b.i)), std::abs(double(a.j - b.j)),
                 std::abs(double(a.k - b.k))};
  std::sort(d, d + 3);  // d[0] smallest
  return d[2] + (std::sqrt(2.0) - 1.0) * d[1] + (std::sqrt(3.0) - std::sqrt(2.0)) * d[0];
}

TEST(MovingAi3d, WarframeA1AgainstItsScenario) {
  GHPF_REQUIRE_SHARED("movingai/3d/A1.3dmap");
  const FitnessVolume p = read_movingai_3dmap(test::shared_data("movingai/3d/A1.3dmap"));
  const VolumeGeometry& g = p.geometry();
  EXPECT_EQ(g.nx, 896);
  EXPECT_EQ(g.ny, 390);
  EXPECT_EQ(g.nz, 255);
  EXPECT_EQ(std::count(p.storage().begin(), p.storage().end(), 0.0), 123236);  // listed voxels
  EXPECT_EQ(p(74, 80, 63), 0.0);  // the file's first voxel line, "74 80 63"
  EXPECT_EQ(p(74, 80, 62), 1.0);  // not listed
  const VolumeScenario scen =
      read_movingai_3dscen(test::shared_data("movingai/3d/A1.3dmap.3dscen"));
  EXPECT_EQ(scen.map, "A1.3dmap");
  ASSERT_EQ(scen.entries.size(), 10000u);
  // The first line as printed: "101 109 191 577 273 142 562.04094761 1.005".
  const VolumeScenarioEntry& e = scen.entries[0];
  EXPECT_EQ(e.start, (VoxelIndex{101, 109, 191}));
  EXPECT_EQ(e.goal, (VoxelIndex{577, 273, 142}));
  EXPECT_DOUBLE_EQ(e.optimal_length, 562.04094761);
  EXPECT_EQ(e.line, 3);
  // Every start and goal lies in a free voxel of the map, and each optimal length is at least
  // the octile distance, by the file's ratio (printed to 3 decimals).
  for (const VolumeScenarioEntry& s : scen.entries) {
    ASSERT_TRUE(g.contains(s.start) && g.contains(s.goal)) << "line " << s.line;
    ASSERT_EQ(p[s.start], 1.0) << "line " << s.line;
    ASSERT_EQ(p[s.goal], 1.0) << "line " << s.line;
    const double h = octile_3d(s.start, s.goal);
    ASSERT_GE(s.optimal_length, h - 1e-6) << "line " << s.line;
    ASSERT_NEAR(s.optimal_length / h, s.ratio, 5.1e-4) << "line " << s.line;
  }
}

TEST(MovingAi3d, SmallFilesAndErrors) {
  TempDir dir;
  write_bytes(dir / "a.3dmap", "voxel 4 3 2\n0 0 0\r\n3 2 1\n\n");
  const FitnessVolume p = read_movingai_3dmap(dir / "a.3dmap");
  EXPECT_EQ(p.geometry().cell_count(), 24u);
  EXPECT_EQ(p(0, 0, 0), 0.0);
  EXPECT_EQ(p(3, 2, 1), 0.0);
  EXPECT_EQ(p(1, 0, 0), 1.0);
  write_bytes(dir / "b.3dmap", "voxel 4 3\n");
  expect_error([&] { read_movingai_3dmap(dir / "b.3dmap"); }, ErrorCode::kFormat,
               {"b.3dmap:1", "voxel X Y Z"});
  write_bytes(dir / "c.3dmap", "voxel 4 3 2\n0 0 0\n4 0 0\n");
  expect_error([&] { read_movingai_3dmap(dir / "c.3dmap"); }, ErrorCode::kFormat,
               {"c.3dmap:3", "x '4'", "0..3"});
  write_bytes(dir / "d.3dmap", "voxel 4 3 2\n0 0\n");
  expect_error([&] { read_movingai_3dmap(dir / "d.3dmap"); }, ErrorCode::kFormat, {"d.3dmap:2"});
  write_bytes(dir / "e.3dmap", "voxel 200000 200000 200000\n");
  expect_error([&] { read_movingai_3dmap(dir / "e.3dmap"); }, ErrorCode::kTooLarge, {"e.3dmap"});
  write_bytes(dir / "a.3dscen", "version 1\na.3dmap\n1 2 1 3 0 0 4.5 1.01\n");
  const VolumeScenario s = read_movingai_3dscen(dir / "a.3dscen");
  ASSERT_EQ(s.entries.size(), 1u);
  EXPECT_EQ(s.entries[0].start, (VoxelIndex{1, 2, 1}));
  write_bytes(dir / "b.3dscen", "version 1\na.3dmap\n1 2 1 3 0 0 4.5\n");
  expect_error([&] { read_movingai_3dscen(dir / "b.3dscen"); }, ErrorCode::kFormat,
               {"b.3dscen:3", "8 fields"});
  write_bytes(dir / "c.3dscen", "version 2\n");
  expect_error([&] { read_movingai_3dscen(dir / "c.3dscen"); }, ErrorCode::kFormat, {"c.3dscen:1"});
}

TEST(NpyVolume, ReadsZYXWithItsSidecar) {
  TempDir dir;
  std::vector<double> values(2 * 3 * 4);
  for (std::size_t n = 0; n < values.size(); ++n) values[n] = double(n) / 24.0;
  write_npy(dir / "p.npy", values, {2, 3, 4});
  EXPECT_EQ(npy_dimensions(dir / "p.npy"), 3u);
  EXPECT_TRUE(is_volume_map(dir / "p.npy", "auto"));
  FitnessVolume p = read_npy_fitness_volume(dir / "p.npy");
  EXPECT_EQ(p.geometry().nx, 4);
  EXPECT_EQ(p.geometry().ny, 3);
  EXPECT_EQ(p.geometry().nz, 2);
  EXPECT_EQ(p(3, 2, 1), 23.0 / 24.0);  // a[k][j][i]
  EXPECT_EQ(p(1, 0, 1), 13.0 / 24.0);
  VolumeGeometry placed = p.geometry();
  placed.resolution = 0.25;
  placed.origin = {1.0, -2.0, 30.0};
  write_volume_sidecar(dir / "p.npy", placed, {2, 3, 4}, "P", "1");
  const LoadedVolume loaded = load_volume(dir / "p.npy");
  EXPECT_EQ(loaded.kind, "npy");
  EXPECT_EQ(loaded.fitness.geometry().resolution, 0.25);
  EXPECT_EQ(loaded.fitness.geometry().origin, (Vec3{1.0, -2.0, 30.0}));
  // A 2D sidecar (origin [x, y]) beside a volume is malformed.
  write_bytes(dir / "p.npy.json",
              R"({"schema": "ghpf.grid/1", "resolution": 1, "origin": [0, 0]})");
  expect_error([&] { load_volume(dir / "p.npy"); }, ErrorCode::kFormat, {"[x, y, z]"});
  write_npy(dir / "flat.npy", values, {6, 4});
  EXPECT_FALSE(is_volume_map(dir / "flat.npy", "auto"));
  expect_error([&] { read_npy_fitness_volume(dir / "flat.npy"); }, ErrorCode::kFormat,
               {"3-D (nz, ny, nx)", "2 dimensions"});
  values[5] = 1.5;
  write_npy(dir / "bad.npy", values, {2, 3, 4});
  expect_error([&] { load_volume(dir / "bad.npy"); }, ErrorCode::kInvalidMap,
               {"(1, 1, 0)", "greater than 1"});
}

TEST(Vtk, WriteThenReadRoundTrips) {
  TempDir dir;
  VolumeGeometry g{5, 4, 3, 0.5, {-1.0, 2.0, 10.25}};
  std::vector<double> v(g.cell_count());
  for (std::size_t n = 0; n < v.size(); ++n) v[n] = std::sin(double(n)) * 0.5 + 0.5;
  std::vector<VtkCellArray> arrays;
  arrays.push_back({"u", 3, [](std::size_t n, double* out) {
                      out[0] = double(n);
                      out[1] = -1.0;
                      out[2] = 1e-300;
                    }});
  arrays.push_back({"P", 1, [&](std::size_t n, double* out) { out[0] = v[n]; }});
  write_vtk_volume(dir / "f.vtk", g, arrays, "a\ntitle");
  const std::string bytes = test::read_bytes(dir / "f.vtk");
  EXPECT_EQ(bytes.rfind("# vtk DataFile Version 3.0\na title\nBINARY\n", 0), 0u);
  EXPECT_NE(bytes.find("DIMENSIONS 6 5 4\n"), std::string::npos);
  EXPECT_NE(bytes.find("CELL_DATA 60\n"), std::string::npos);
  const FitnessVolume p = read_vtk_fitness(dir / "f.vtk");  // skips "u", reads "P"
  EXPECT_EQ(p.geometry().nx, 5);
  EXPECT_EQ(p.geometry().ny, 4);
  EXPECT_EQ(p.geometry().nz, 3);
  EXPECT_EQ(p.geometry().resolution, 0.5);
  EXPECT_EQ(p.geometry().origin, g.origin);
  EXPECT_EQ(p.storage(), v);  // bit for bit
  EXPECT_TRUE(is_volume_map(dir / "f.vtk", "auto"));
  EXPECT_EQ(load_volume(dir / "f.vtk").kind, "vtk");
}

TEST(Vtk, ReadsAsciiPointDataAndRefusesBadFiles) {
  TempDir dir;
  // POINT_DATA: one voxel per point, ORIGIN the first voxel's centre.
  write_bytes(dir / "a.vtk",
              "# vtk DataFile Version 2.0\nhand made\nASCII\nDATASET STRUCTURED_POINTS\n"
              "DIMENSIONS 2 2 2\nSPACING 2 2 2\nORIGIN 1 1 1\nPOINT_DATA 8\n"
              "SCALARS fitness unsigned_char\nLOOKUP_TABLE default\n0 1 1 1\n1 1 1 0\n");
  const FitnessVolume p = read_vtk_fitness(dir / "a.vtk");
  EXPECT_EQ(p.geometry().nx, 2);
  EXPECT_EQ(p.geometry().origin, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_EQ(p(0, 0, 0), 0.0);
  EXPECT_EQ(p(1, 1, 1), 0.0);
  EXPECT_EQ(p(1, 0, 0), 1.0);
  auto bad = [&](const std::string& name, const std::string& text, ErrorCode code,
                 std::vector<std::string> parts) {
    write_bytes(dir / name, text);
    parts.push_back(name);
    expect_error([&] { read_vtk_fitness(dir / name); }, code, parts);
  };
  const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\n";
  bad("b.vtk", "hello\n", ErrorCode::kFormat, {"legacy VTK"});
  bad("c.vtk", head + "DATASET RECTILINEAR_GRID\n", ErrorCode::kFormat, {"STRUCTURED_POINTS"});
  bad("d.vtk", head + "DATASET STRUCTURED_POINTS\nDIMENSIONS 3 3 3\nSPACING 1 1 2\nCELL_DATA 8\n",
      ErrorCode::kInvalidMap, {"cubic"});
  bad("e.vtk", head + "DATASET STRUCTURED_POINTS\nDIMENSIONS 3 3 3\nSPACING 1 1 1\nCELL_DATA 9\n",
      ErrorCode::kFormat, {"does not match"});
  bad("f.vtk",
      head +
          "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nSPACING 1 1 1\nCELL_DATA 1\n"
          "SCALARS P double 1\nLOOKUP_TABLE default\n",
      ErrorCode::kFormat, {"truncated"});
  bad("g.vtk",
      "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 3 3\n"
      "SPACING 1 1 1\nCELL_DATA 8\nSCALARS P double 1\nLOOKUP_TABLE default\nabc",
      ErrorCode::kFormat, {"truncated binary"});
  bad("h.vtk",
      head +
          "DATASET STRUCTURED_POINTS\nDIMENSIONS 40001 40001 40001\nSPACING 1 1 1\n"
          "CELL_DATA 1\n",
      ErrorCode::kTooLarge, {});
}

TEST(PathIo3d, JsonHasZAndOrientationsAlongThePath) {
  TempDir dir;
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 1, 1}, {1, 1, 1}, {1, 3, 1}, {1, 3, 0}};
  write_path(dir / "p.json", points, "world");
  const auto doc = nlohmann::json::parse(test::read_bytes(dir / "p.json"));
  ASSERT_EQ(doc["poses"].size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& pose = doc["poses"][k]["pose"];
    EXPECT_EQ(pose["position"]["z"].get<double>(), points[k].z);
    // The orientation turns the x axis onto the direction of the segment that leaves the pose
    // (the one before for a repeated point and for the last pose).
    const double x = pose["orientation"]["x"], y = pose["orientation"]["y"],
                 z = pose["orientation"]["z"], w = pose["orientation"]["w"];
    const Vec3 along{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
    std::size_t from = std::min(k, points.size() - 2);
    while (from > 0 && norm(points[from + 1] - points[from]) == 0.0) --from;
    Vec3 d = points[from + 1] - points[from];
    d = (1.0 / norm(d)) * d;
    EXPECT_NEAR(norm(along - d), 0.0, 1e-12) << k;
  }
  write_path(dir / "p.csv", points);
  EXPECT_EQ(test::read_bytes(dir / "p.csv").substr(0, 18), "x,y,z\n0,0,0\n1,1,1\n");
  expect_error([&] { write_path(dir / "p.txt", points); }, ErrorCode::kUsage, {".json or .csv"});
}

}  // namespace
}  // namespace ghpf::io
