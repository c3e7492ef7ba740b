// SPDX-License-Identifier: Apache-2.0
// Terrain to P on analytic surfaces: a plane (exact slope everywhere), a cone (constant slope
// away from its apex), and the bilinear resampling of a plane on non-square cells.
#include <gtest/gtest.h>

#include <cmath>

#include "ghpf/error.hpp"
#include "ghpf/maptools/terrain.hpp"

namespace ghpf::maptools {
namespace {

TEST(Slope, PlaneIsExactAtEveryCellEdgesIncluded) {
  const GridGeometry g{17, 11, 30.0, {}};
  Field<double> z(g);
  const double a = 0.12, b = -0.05;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) z(i, j) = 400.0 + a * (i + 0.5) * 30.0 + b * (j + 0.5) * 30.0;
  const Field<double> s = slope(z);
  for (const double v : s.storage()) EXPECT_NEAR(v, std::hypot(a, b), 1e-12);
}

TEST(Slope, ConeHasItsFlankSlopeAwayFromTheApex) {
  const GridGeometry g{41, 41, 5.0, {}};
  Field<double> z(g);
  const double c = 0.4;  // rise per metre of radius
  const Vec2 apex{102.5, 102.5};
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) z(i, j) = c * norm(g.cell_center({i, j}) - apex);
  const Field<double> s = slope(z);
  int checked = 0;
  for (int j = 1; j + 1 < g.ny; ++j) {
    for (int i = 1; i + 1 < g.nx; ++i) {
      const double r = norm(g.cell_center({i, j}) - apex);
      if (r < 25.0) continue;
      // Central differences of a cone: error O((h/r)^2) from the curvature of the iso-lines.
      EXPECT_NEAR(s(i, j), c, c * 0.6 * (5.0 / r) * (5.0 / r)) << i << "," << j;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_NEAR(s(20, 20), 0.0, 1e-12);  // the apex itself: symmetric differences cancel
}

TEST(SlopeToFitness, GaussianOfSlopeAndTheForbiddenSteepCells) {
  Field<double> s({5, 1, 1.0, {}}, std::vector<double>{0.0, 0.25, 0.45, 0.5, 0.50001});
  const FitnessMap p = slope_to_fitness(s, {0.25, 0.5, 0});
  EXPECT_EQ(p(0, 0), 1.0);
  EXPECT_NEAR(p(1, 0), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(p(2, 0), std::exp(-3.24), 1e-15);
  EXPECT_NEAR(p(3, 0), std::exp(-4.0), 1e-15);  // s_max itself is admissible
  EXPECT_EQ(p(4, 0), 0.0);
  const FitnessMap q = slope_to_fitness(s, {0.25, 0.5, 100});
  EXPECT_DOUBLE_EQ(q(1, 0), 0.37);
  EXPECT_DOUBLE_EQ(q(2, 0), 0.04);
  EXPECT_DOUBLE_EQ(q(3, 0), 0.02);
  EXPECT_EQ(q(4, 0), 0.0);
  Field<double> steep_but_allowed({1, 1, 1.0, {}}, std::vector<double>{0.9});
  EXPECT_DOUBLE_EQ(slope_to_fitness(steep_but_allowed, {0.25, 1.0, 100})(0, 0), 0.01);
  EXPECT_THROW(slope_to_fitness(s, {0.0, 0.5, 0}), Error);
  EXPECT_THROW(slope_to_fitness(s, {0.25, 0.5, -1}), Error);
}

TEST(Resample, PlaneOnNonSquareCellsStaysThePlane) {
  // A DEM of 74.6 m x 92.5 m cells (like 3 arc-seconds at 36.6 N) holding z = a x + b y at its
  // cell centres; bilinear interpolation reproduces a plane exactly, away from the half-cell
  // border where it clamps.
  ElevationGrid dem;
  dem.dx = 74.6;
  dem.dy = 92.5;
  dem.z = Field<double>({40, 30, 1.0, {}});
  const double a = 0.01, b = 0.03;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i) dem.z(i, j) = a * (i + 0.5) * dem.dx + b * (j + 0.5) * dem.dy;
  const Field<double> h = resample_bilinear(dem, 90.0);
  EXPECT_EQ(h.nx(), static_cast<int>(std::floor(40 * 74.6 / 90.0)));
  EXPECT_EQ(h.ny(), static_cast<int>(std::floor(30 * 92.5 / 90.0)));
  EXPECT_EQ(h.geometry().resolution, 90.0);
  int checked = 0;
  for (int j = 0; j < h.ny(); ++j) {
    for (int i = 0; i < h.nx(); ++i) {
      const Vec2 c = h.geometry().cell_center({i, j});
      if (c.x < 0.5 * dem.dx || c.y < 0.5 * dem.dy || c.x > 39.5 * dem.dx || c.y > 29.5 * dem.dy)
        continue;
      EXPECT_NEAR(h(i, j), a * c.x + b * c.y, 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 800);
  const Field<double> s = slope(h);
  EXPECT_NEAR(s(10, 10), std::hypot(a, b), 1e-12);
  EXPECT_THROW(resample_bilinear(dem, 1e6), Error);
  EXPECT_THROW(resample_bilinear(dem, 0.0), Error);
}

// A resolution so fine that a side exceeds any integer was converted to int64 before the size
// check (undefined behaviour, UBSan's float-cast-overflow); refused in doubles now.
TEST(Terrain, ResolutionFinerThanAnyGridIsTooLarge) {
  ElevationGrid dem{Field<double>(GridGeometry{4, 3, 1.0, {}}, 0.0), 1e300, 1e300};
  try {
    resample_bilinear(dem, 1e-300);
    ADD_FAILURE() << "resampled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kTooLarge);
    EXPECT_NE(std::string(e.what()).find("beyond any that fits in memory"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ghpf::maptools
