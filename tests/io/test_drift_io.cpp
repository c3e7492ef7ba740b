// SPDX-License-Identifier: Apache-2.0
// Drift readers (.npy, CSV, NetCDF) and generator specs against hand-computed values.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "ghpf/io/drift_io.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/potential/drift_field.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

const GridGeometry kMap{4, 3, 2.0, {10.0, 20.0}};  // centres x 11, 13, 15, 17; y 21, 23, 25

void expect_near(Vec2 a, Vec2 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

TEST(DriftSpec, GeneratorsMatchTheCore) {
  const LoadedDrift u = load_drift("uniform:1.5,-2", kMap);
  EXPECT_EQ(u.kind, "uniform");
  for (const Vec2 v : u.field.values()) EXPECT_EQ(v, (Vec2{1.5, -2.0}));
  EXPECT_EQ(load_drift("vortex:cw:3", kMap).field.storage(),
            vortex_drift(kMap, Rotation::kClockwise, 3.0).storage());
  EXPECT_EQ(load_drift("vortex:ccw", kMap).field.storage(),
            vortex_drift(kMap, Rotation::kCounterClockwise, 1.0).storage());
  EXPECT_EQ(load_drift("random:5:10", kMap).field.storage(), random_drift(kMap, 5, 10.0).storage());
  EXPECT_EQ(load_drift("random:5", kMap).field.storage(),
            random_drift(kMap, 5, default_correlation_length(kMap)).storage());
}

TEST(DriftSpec, MalformedSpecsAreUsageErrors) {
  for (const char* spec : {"uniform:1", "uniform:1,x", "vortex:up", "vortex:ccw:-1", "random:-1",
                           "random:1:0", "random:", "nothing.txt", "a.npy,b.csv"}) {
    expect_error([&] { load_drift(spec, kMap); }, ErrorCode::kUsage, {"--drift"});
  }
}

TEST(DriftNpy, SameShapeIsCellForCellAndRoundTrips) {
  TempDir dir;
  DriftField d(kMap);
  for (int j = 0; j < kMap.ny; ++j) {
    for (int i = 0; i < kMap.nx; ++i) d(i, j) = {0.1 * i + j, -0.5 * j};
  }
  write_drift_npy(dir / "d.npy", d);  // with its sidecar: placed exactly on the map
  EXPECT_EQ(load_drift((dir / "d.npy").string(), kMap).field.storage(), d.storage());
  std::filesystem::remove(dir / "d.npy.json");  // without: same shape = the map's cells
  EXPECT_EQ(load_drift((dir / "d.npy").string(), kMap).field.storage(), d.storage());
}

// A volume of 4 x 3 x 2 voxels of 2 m, placed off the origin.
VolumeGeometry volume() {
  VolumeGeometry g{};
  g.nx = 4;
  g.ny = 3;
  g.nz = 2;
  g.resolution = 2.0;
  g.origin = {10.0, 20.0, -4.0};
  return g;
}

TEST(DriftSpec, VolumeGeneratorsMatchTheCore) {
  const VolumeGeometry g = volume();
  const LoadedVolumeDrift u = load_drift("uniform:1.5,-2,0.25", g);
  EXPECT_EQ(u.kind, "uniform");
  EXPECT_EQ(u.description, "uniform (1.5, -2, 0.25) m/s");
  EXPECT_EQ(u.field.size(), g.cell_count());
  for (const Vec3& v : u.field.values()) EXPECT_EQ(v, (Vec3{1.5, -2.0, 0.25}));
  EXPECT_EQ(load_drift("vortex:cw:3", g).field.storage(),
            vortex_drift(g, Rotation::kClockwise, 3.0).storage());
  EXPECT_EQ(load_drift("random:5:10", g).field.storage(), random_drift(g, 5, 10.0).storage());
  // A volume's uniform drift has three components; the map's sources are 2D.
  for (const char* spec : {"uniform:1,2", "uniform:1,2,3,4", "u.npy,v.npy", "d.csv", "d.nc"}) {
    expect_error([&] { load_drift(spec, g); }, ErrorCode::kUsage, {"--drift"});
  }
  DriftLoadOptions region;
  region.region = std::array<double, 4>{0.0, 0.0, 1.0, 1.0};
  expect_error([&] { load_drift("d.npy", g, region); }, ErrorCode::kUsage, {"--drift-region"});
}

TEST(DriftNpy, AVolumeDriftRoundTripsOnItsVoxels) {
  TempDir dir;
  const VolumeGeometry g = volume();
  VolumeDriftField d(g);
  for (std::size_t c = 0; c < d.size(); ++c) {
    const double x = static_cast<double>(c);
    d.storage()[c] = {0.1 * x, -x, 0.5 + x};
  }
  write_drift_npy(dir / "d.npy", d);  // (nz, ny, nx, 3) and its sidecar
  EXPECT_EQ(read_npy(dir / "d.npy").shape, (std::vector<std::size_t>{2, 3, 4, 3}));
  const LoadedVolumeDrift back = load_drift((dir / "d.npy").string(), g);
  EXPECT_EQ(back.kind, "npy");
  EXPECT_EQ(back.field.storage(), d.storage());
  // Placed elsewhere by its sidecar, or of another shape: not this volume's drift.
  VolumeGeometry moved = g;
  moved.origin.z = 0.0;
  expect_error([&] { load_drift((dir / "d.npy").string(), moved); }, ErrorCode::kInvalidProblem,
               {"d.npy", "sidecar"});
  VolumeGeometry taller = g;
  taller.nz = 3;
  expect_error([&] { load_drift((dir / "d.npy").string(), taller); }, ErrorCode::kInvalidProblem,
               {"d.npy", "(3, 3, 4, 3)"});
  // A map's drift array is not a volume's.
  write_drift_npy(dir / "map.npy", DriftField(kMap));
  expect_error([&] { load_drift((dir / "map.npy").string(), g); }, ErrorCode::kFormat,
               {"map.npy", "(nz, ny, nx, 3)"});
  // NaN drift is named like a map's.
  d.storage()[5].z = std::nan("");
  write_drift_npy(dir / "nan.npy", d);
  expect_error([&] { load_drift((dir / "nan.npy").string(), g); }, ErrorCode::kInvalidMap,
               {"voxel (1, 1, 0)"});
}

TEST(DriftNpy, TwoArraysAndACoarseFieldStretchedOverTheMap) {
  TempDir dir;
  // 2 x 2 components spread over the map's 8 m x 6 m: centres x 12, 16 and y 21.5, 24.5.
  write_npy(dir / "u.npy", {0.0, 4.0, 0.0, 4.0}, {2, 2});
  write_npy(dir / "v.npy", {1.0, 1.0, 7.0, 7.0}, {2, 2});
  const DriftField d =
      load_drift((dir / "u.npy").string() + "," + (dir / "v.npy").string(), kMap).field;
  expect_near(d(0, 0), {0.0, 1.0});  // x 11 is in the edge half cell; y 21 too
  expect_near(d(1, 1), {1.0, 4.0});  // x 13: a quarter of the way; y 23: halfway
  expect_near(d(3, 2), {4.0, 7.0});
}

TEST(DriftNpy, BadArraysGiveClearErrors) {
  TempDir dir;
  write_npy(dir / "flat.npy", std::vector<double>(12, 0.0), {3, 4});
  expect_error([&] { load_drift((dir / "flat.npy").string(), kMap); }, ErrorCode::kFormat,
               {"flat.npy", "(ny, nx, 2)", "(3, 4)"});
  std::vector<double> nan(24, 0.0);
  nan[9] = std::nan("");
  write_npy(dir / "nan.npy", nan, {3, 4, 2});
  expect_error([&] { load_drift((dir / "nan.npy").string(), kMap); }, ErrorCode::kInvalidMap,
               {"nan.npy", "not finite"});
  write_npy(dir / "v.npy", std::vector<double>(6, 0.0), {2, 3});
  expect_error(
      [&] { load_drift((dir / "flat.npy").string() + "," + (dir / "v.npy").string(), kMap); },
      ErrorCode::kFormat, {"v.npy", "differs"});
  expect_error([&] { load_drift((dir / "none.npy").string(), kMap); }, ErrorCode::kIo,
               {"none.npy"});
}

TEST(DriftCsv, MetreGridInAnyRowOrder) {
  TempDir dir;
  // u = x - 10, v = 2 (y - 20) on x in {10, 18}, y in {20, 26}: bilinear is exact.
  test::write_bytes(dir / "d.csv",
                    "X,y,U,v,comment\n18,26,8,12,a\n10,20,0,0,b\n18,20,8,0,c\n10,26,0,12,d\n");
  const DriftField d = load_drift((dir / "d.csv").string(), kMap).field;
  for (int j = 0; j < kMap.ny; ++j) {
    for (int i = 0; i < kMap.nx; ++i) {
      const Vec2 c = kMap.cell_center({i, j});
      expect_near(d(i, j), {c.x - 10.0, 2.0 * (c.y - 20.0)});
    }
  }
}

TEST(DriftCsv, BadTablesGiveClearErrors) {
  TempDir dir;
  test::write_bytes(dir / "cols.csv", "x,y,speed\n1,2,3\n");
  expect_error([&] { load_drift((dir / "cols.csv").string(), kMap); }, ErrorCode::kFormat,
               {"cols.csv:1", "u,v"});
  test::write_bytes(dir / "num.csv", "x,y,u,v\n1,2,3,4\n5,2,x,4\n");
  expect_error([&] { load_drift((dir / "num.csv").string(), kMap); }, ErrorCode::kFormat,
               {"num.csv:3", "'x'"});
  test::write_bytes(dir / "holes.csv", "x,y,u,v\n0,0,1,1\n1,0,1,1\n0,1,1,1\n");
  expect_error([&] { load_drift((dir / "holes.csv").string(), kMap); }, ErrorCode::kFormat,
               {"full grid"});
  test::write_bytes(dir / "far.csv", "x,y,u,v\n0,0,1,1\n1,0,1,1\n0,1,1,1\n1,1,1,1\n");
  expect_error([&] { load_drift((dir / "far.csv").string(), kMap); }, ErrorCode::kInvalidProblem,
               {"does not cover the map"});
}

// A tiny NetCDF file written with the netCDF C API: latitude decreasing (north first, as many
// files store it), two times, U/V with a _FillValue.
void write_nc(const std::filesystem::path& path, bool with_fill_hole, const char* u_name = "U") {
  int id = 0, dlat = 0, dlon = 0, dtime = 0, vlat = 0, vlon = 0, vtime = 0, vu = 0, vv = 0;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &id), NC_NOERR);
  nc_def_dim(id, "time", 2, &dtime);
  nc_def_dim(id, "lat", 2, &dlat);
  nc_def_dim(id, "lon", 3, &dlon);
  nc_def_var(id, "time", NC_DOUBLE, 1, &dtime, &vtime);
  nc_def_var(id, "lat", NC_DOUBLE, 1, &dlat, &vlat);
  nc_def_var(id, "lon", NC_DOUBLE, 1, &dlon, &vlon);
  nc_put_att_text(id, vlat, "units", 13, "degrees_north");
  nc_put_att_text(id, vlon, "units", 12, "degrees_east");
  const int dims[3] = {dtime, dlat, dlon};
  nc_def_var(id, u_name, NC_FLOAT, 3, dims, &vu);
  nc_def_var(id, "V", NC_FLOAT, 3, dims, &vv);
  const float fill = -999.0f;
  nc_put_att_float(id, vu, "_FillValue", NC_FLOAT, 1, &fill);
  nc_put_att_text(id, vu, "units", 3, "m/s");
  nc_put_att_text(id, vv, "units", 3, "m/s");
  ASSERT_EQ(nc_enddef(id), NC_NOERR);
  const double time[2] = {1, 7}, lat[2] = {40, 20}, lon[3] = {0, 10, 20};
  nc_put_var_double(id, vtime, time);
  nc_put_var_double(id, vlat, lat);
  nc_put_var_double(id, vlon, lon);
  // time 0: U = lon / 10 + (lat == 40 ? 10 : 0); V = lat. time 1: all 5.
  float u[12], v[12];
  for (int t = 0; t < 2; ++t) {
    for (int a = 0; a < 2; ++a) {
      for (int o = 0; o < 3; ++o) {
        const int k = t * 6 + a * 3 + o;
        u[k] = t == 0 ? static_cast<float>(lon[o] / 10 + (a == 0 ? 10 : 0)) : 5.0f;
        v[k] = t == 0 ? static_cast<float>(lat[a]) : 5.0f;
      }
    }
  }
  if (with_fill_hole) u[4] = fill;
  nc_put_var_float(id, vu, u);
  nc_put_var_float(id, vv, v);
  ASSERT_EQ(nc_close(id), NC_NOERR);
}

TEST(DriftNetcdf, LatLonGridOnARegion) {
  TempDir dir;
  write_nc(dir / "w.nc", false);
  // A 2 x 2 map spanning lon 0..20, lat 20..40: centres at lon 5, 15 and lat 25, 35.
  const GridGeometry map{2, 2, 1000.0, {0.0, 0.0}};
  DriftLoadOptions o;
  o.region = std::array<double, 4>{0.0, 20.0, 20.0, 40.0};
  const LoadedDrift d = load_drift((dir / "w.nc").string(), map, o);
  EXPECT_EQ(d.kind, "netcdf");
  // At (5, 25): U = 0.5 + 10 * 0.25 = 3, V = 25. At (15, 35): U = 1.5 + 7.5 = 9, V = 35.
  expect_near(d.field(0, 0), {3.0, 25.0}, 1e-6);
  expect_near(d.field(1, 1), {9.0, 35.0}, 1e-6);
  o.time_index = 1;
  expect_near(load_drift((dir / "w.nc").string(), map, o).field(1, 0), {5.0, 5.0}, 1e-6);
  // Without a region the map spans the file's own grid: lon 0..20, lat 20..40 again.
  expect_near(load_drift((dir / "w.nc").string(), map).field(0, 0), {3.0, 25.0}, 1e-6);
}

TEST(DriftNetcdf, BadFilesGiveClearErrors) {
  TempDir dir;
  const GridGeometry map{2, 2, 1000.0, {0.0, 0.0}};
  write_nc(dir / "hole.nc", true);
  expect_error([&] { load_drift((dir / "hole.nc").string(), map); }, ErrorCode::kInvalidMap,
               {"hole.nc", "missing value"});
  write_nc(dir / "names.nc", false, "zonal");
  expect_error([&] { load_drift((dir / "names.nc").string(), map); }, ErrorCode::kFormat,
               {"names.nc", "--drift-vars"});
  DriftLoadOptions named;
  named.u_variable = "zonal";
  named.v_variable = "V";
  EXPECT_NO_THROW(load_drift((dir / "names.nc").string(), map, named));
  named.u_variable = "nope";
  expect_error([&] { load_drift((dir / "names.nc").string(), map, named); }, ErrorCode::kFormat,
               {"no variable 'nope'"});
  DriftLoadOptions late;
  late.time_index = 2;
  write_nc(dir / "ok.nc", false);
  expect_error([&] { load_drift((dir / "ok.nc").string(), map, late); }, ErrorCode::kFormat,
               {"--drift-time 2"});
  DriftLoadOptions far;
  far.region = std::array<double, 4>{0.0, 50.0, 20.0, 60.0};
  expect_error([&] { load_drift((dir / "ok.nc").string(), map, far); }, ErrorCode::kInvalidProblem,
               {"does not cover the map"});
  test::write_bytes(dir / "junk.nc", "not a netcdf file");
  expect_error([&] { load_drift((dir / "junk.nc").string(), map); }, ErrorCode::kFormat,
               {"junk.nc", "NetCDF"});
}

// Issue 14 (the netcdf fuzzer): libnetcdf allocates by the lengths a classic header declares,
// and ghpf by a variable's declared shape. Both are bounded before anything is read: a classic
// file cut short, and a NetCDF-4 file of a few kB declaring a grid beyond the cell limit.
TEST(DriftNetcdf, DeclaredSizesAreBoundedBeforeReading) {
  TempDir dir;
  const GridGeometry map{2, 2, 1000.0, {0.0, 0.0}};
  write_nc(dir / "whole.nc", false);
  const std::string whole = test::read_bytes(dir / "whole.nc");
  test::write_bytes(dir / "cut.nc", whole.substr(0, whole.size() - 8));
  expect_error([&] { load_drift((dir / "cut.nc").string(), map); }, ErrorCode::kFormat,
               {"cut.nc", "corrupt NetCDF header: the data of variable 'V'", "runs past the end"});
  // A name of 2^31 bytes in a header of a few hundred (the length sits right after the 4-byte
  // count of the dimension list: magic, numrecs, tag, count, then the first name's length).
  std::string long_name = whole;
  long_name.replace(16, 4, std::string("\x7f\xff\xff\xff", 4));
  test::write_bytes(dir / "name.nc", long_name);
  expect_error([&] { load_drift((dir / "name.nc").string(), map); }, ErrorCode::kFormat,
               {"name.nc", "a dimension name at byte 16 declares 2147483647 bytes"});

  int id = 0, dlat = 0, dlon = 0, vlat = 0, vlon = 0, vu = 0, vv = 0;
  const std::string huge = (dir / "huge.nc").string();
  ASSERT_EQ(nc_create(huge.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  nc_def_dim(id, "lat", 200000, &dlat);
  nc_def_dim(id, "lon", 200000, &dlon);
  nc_def_var(id, "lat", NC_DOUBLE, 1, &dlat, &vlat);
  nc_def_var(id, "lon", NC_DOUBLE, 1, &dlon, &vlon);
  const int dims[2] = {dlat, dlon};
  nc_def_var(id, "U", NC_FLOAT, 2, dims, &vu);
  nc_def_var(id, "V", NC_FLOAT, 2, dims, &vv);
  ASSERT_EQ(nc_close(id), NC_NOERR);  // nothing written: every value reads as the fill value
  EXPECT_LT(std::filesystem::file_size(huge), 100000u);
  expect_error([&] { load_drift(huge, map); }, ErrorCode::kTooLarge,
               {"huge.nc", "drift variable 'U'", "200000 x 200000"});
}

// Issue 14: U and V defined but never written, without a _FillValue attribute, read as the
// type's default fill value (9.96921e36 m/s for a float) and were planned with. libnetcdf's fill
// value is a missing value whether the attribute names it or not.
TEST(DriftNetcdf, UnwrittenValuesAreMissingWithoutAFillValueAttribute) {
  TempDir dir;
  const GridGeometry map{2, 2, 1.0, {0.0, 0.0}};
  for (const int format : {NC_CLOBBER, NC_CLOBBER | NC_NETCDF4}) {
    const std::string path = (dir / "unwritten.nc").string();
    int id = 0, dy = 0, dx = 0, vy = 0, vx = 0, vu = 0, vv = 0;
    ASSERT_EQ(nc_create(path.c_str(), format, &id), NC_NOERR);
    nc_def_dim(id, "y", 3, &dy);
    nc_def_dim(id, "x", 4, &dx);
    nc_def_var(id, "y", NC_DOUBLE, 1, &dy, &vy);
    nc_def_var(id, "x", NC_DOUBLE, 1, &dx, &vx);
    nc_put_att_text(id, vy, "units", 1, "m");
    nc_put_att_text(id, vx, "units", 1, "m");
    const int dims[2] = {dy, dx};
    nc_def_var(id, "U", NC_FLOAT, 2, dims, &vu);
    nc_def_var(id, "V", NC_FLOAT, 2, dims, &vv);
    ASSERT_EQ(nc_enddef(id), NC_NOERR);
    const double ys[3] = {-1, 0, 1}, xs[4] = {-1, 0, 1, 2};
    nc_put_var_double(id, vy, ys);
    nc_put_var_double(id, vx, xs);
    ASSERT_EQ(nc_close(id), NC_NOERR);
    expect_error([&] { load_drift(path, map); }, ErrorCode::kInvalidMap,
                 {"unwritten.nc", "variable 'U' has a missing value at row 0, column 0"});
  }
}

TEST(DriftNetcdf, RealWindFileAgreesWithItsCsv) {
  GHPF_REQUIRE_SHARED("drift/ncar_uv300_wind/uv300.nc");
  // January 300 hPa winds: the NetCDF (float) and its CSV (3 decimals) on a 64 x 32 map of the
  // globe; the longitude wraps, so the whole 360 degrees are covered.
  const GridGeometry map{64, 32, 1.0, {0.0, 0.0}};
  const DriftField nc =
      load_drift(test::shared_data("drift/ncar_uv300_wind/uv300.nc").string(), map).field;
  const DriftField csv =
      load_drift(test::shared_data("drift/ncar_uv300_wind/uv300_month01.csv").string(), map).field;
  double worst = 0.0;
  for (std::size_t k = 0; k < nc.size(); ++k) {
    worst = std::max(worst, norm(nc.storage()[k] - csv.storage()[k]));
  }
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(max_speed(nc), 30.0);  // the jet streams
  EXPECT_LT(max_speed(nc), 100.0);
}

}  // namespace
}  // namespace ghpf::io
