// SPDX-License-Identifier: Apache-2.0
// Drift fields: generators and resampling against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ghpf/error.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf {
namespace {

GridGeometry square(int n, double res = 1.0) {
  return GridGeometry{n, n, res, {0.0, 0.0}};
}

template <class F>
ErrorCode code_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;  // "did not throw"
}

TEST(DriftField, UniformIsTheSameEverywhere) {
  const DriftField d = uniform_drift(square(4), {0.5, -2.0});
  for (const Vec2 v : d.values()) EXPECT_EQ(v, (Vec2{0.5, -2.0}));
  EXPECT_DOUBLE_EQ(max_speed(d), std::hypot(0.5, 2.0));
}

TEST(DriftField, VortexMatchesHandValues) {
  // 10 x 10 cells of 1 m: centre (5, 5), R = 5, S = 2, omega = 0.4 1/s.
  const DriftField ccw = vortex_drift(square(10), Rotation::kCounterClockwise, 2.0);
  // Cell (9, 5): centre (9.5, 5.5), r = (4.5, 0.5): Psi = 0.4 (-0.5, 4.5) = (-0.2, 1.8).
  EXPECT_NEAR(ccw(9, 5).x, -0.2, 1e-12);
  EXPECT_NEAR(ccw(9, 5).y, 1.8, 1e-12);
  // South of the centre the ccw flow goes east.
  EXPECT_GT(ccw(5, 0).x, 0.0);
  const DriftField cw = vortex_drift(square(10), Rotation::kClockwise, 2.0);
  EXPECT_NEAR(cw(9, 5).x, 0.2, 1e-12);
  EXPECT_NEAR(cw(9, 5).y, -1.8, 1e-12);
  // |Psi| = S on the inscribed circle: cell (9, 5) sits at r = sqrt(20.5) ~ 4.53 m, not 5 m.
  EXPECT_NEAR(norm(ccw(9, 5)), 2.0 * std::sqrt(20.5) / 5.0, 1e-12);
}

TEST(DriftField, SmoothingMatchesTheHandComputedKernel) {
  // A unit impulse in the middle of 21 x 21, sigma = 1 cell: the kernel is exp(-t^2/2) for
  // |t| <= 3, normalised by 1 + 2 (e^-0.5 + e^-2 + e^-4.5) = 2.505960, so the centre is
  // (1 / 2.505960)^2 = 0.159241 and the sum stays 1.
  std::vector<double> a(21 * 21, 0.0);
  a[10 * 21 + 10] = 1.0;
  const std::vector<double> s = gaussian_smooth(a, 21, 21, 1.0);
  EXPECT_NEAR(s[10 * 21 + 10], 0.159241, 1e-6);
  EXPECT_NEAR(s[10 * 21 + 11], 0.159241 * std::exp(-0.5), 1e-6);
  EXPECT_DOUBLE_EQ(s[10 * 21 + 14], 0.0);  // beyond 3 sigma
  double sum = 0.0;
  for (double v : s) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // A constant stays constant, edges included (mirrored, not zero-padded).
  const std::vector<double> c = gaussian_smooth(std::vector<double>(35, 3.0), 7, 5, 4.0);
  for (double v : c) EXPECT_NEAR(v, 3.0, 1e-12);
}

TEST(DriftField, RandomIsReproducibleScaledAndCorrelated) {
  const GridGeometry g = square(128);
  const DriftField a = random_drift(g, 42, 8.0);
  const DriftField b = random_drift(g, 42, 8.0);
  const DriftField c = random_drift(g, 43, 8.0);
  EXPECT_EQ(a.storage(), b.storage());
  EXPECT_NE(a.storage(), c.storage());
  EXPECT_NEAR(max_speed(a), 1.0, 1e-12);
  // Correlation at lag r should be exp(-r^2 / L^2): measured on u at lags 0, 4, 8 cells.
  auto correlation = [&](int lag) {
    double sxy = 0.0, sxx = 0.0, mean = 0.0;
    int count = 0;
    for (const Vec2 v : a.values()) mean += v.x;
    mean /= static_cast<double>(a.size());
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i + lag < g.nx; ++i) {
        sxy += (a(i, j).x - mean) * (a(i + lag, j).x - mean);
        sxx += (a(i, j).x - mean) * (a(i, j).x - mean);
        ++count;
      }
    }
    return sxy / sxx;
  };
  EXPECT_NEAR(correlation(4), std::exp(-0.25), 0.1);
  EXPECT_NEAR(correlation(8), std::exp(-1.0), 0.1);
  EXPECT_NEAR(correlation(20), 0.0, 0.15);
  EXPECT_DOUBLE_EQ(default_correlation_length(GridGeometry{40, 20, 2.0, {}}), 4.0);
}

TEST(DriftField, ValidateNamesTheBadCell) {
  DriftField d = uniform_drift(square(3), {1.0, 0.0});
  d(2, 1) = {std::nan(""), 0.0};
  try {
    validate_drift(d, "x.npy");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidMap);
    EXPECT_NE(std::string(e.what()).find("x.npy: drift at cell (2, 1)"), std::string::npos);
  }
}

TEST(DriftField, DriftAtIsBilinearBetweenCentres) {
  DriftField d(square(2), Vec2{});
  d(0, 0) = {0.0, 0.0};
  d(1, 0) = {2.0, 0.0};
  d(0, 1) = {0.0, 4.0};
  d(1, 1) = {2.0, 4.0};
  const Vec2 mid = drift_at(d, {1.0, 1.0});  // halfway between all four centres
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, 2.0);
  EXPECT_EQ(drift_at(d, {0.1, 0.2}), d(0, 0));  // outer half cell: the edge value
  EXPECT_DOUBLE_EQ(drift_at(d, {0.75, 1.5}).x, 0.5);
}

SampledDrift linear_source() {
  // u = 2x + 3y, v = -y on an uneven grid: bilinear interpolation reproduces it exactly.
  SampledDrift s;
  s.xs = {-1.0, 0.5, 3.0, 11.0};
  s.ys = {-2.0, 4.0, 9.0};
  for (double y : s.ys) {
    for (double x : s.xs) s.values.push_back({2 * x + 3 * y, -y});
  }
  return s;
}

TEST(DriftResample, BilinearReproducesALinearField) {
  const GridGeometry map{5, 4, 2.0, {0.0, 0.0}};  // centres x 1..9, y 1..7
  const DriftField d = resample_drift(linear_source(), map, {}, {}, "src");
  for (int j = 0; j < map.ny; ++j) {
    for (int i = 0; i < map.nx; ++i) {
      const Vec2 c = map.cell_center({i, j});
      EXPECT_NEAR(d(i, j).x, 2 * c.x + 3 * c.y, 1e-12);
      EXPECT_NEAR(d(i, j).y, -c.y, 1e-12);
    }
  }
}

TEST(DriftResample, AffinePlacementAndEdgeHalfCell) {
  // A 2 x 1 source whose centres are the map's outer centres after the affine map: the outer
  // half cells hold the edge values.
  SampledDrift s;
  s.xs = {10.0, 20.0};
  s.ys = {0.0};
  s.values = {{1.0, 0.0}, {3.0, 0.0}};
  const GridGeometry map{4, 1, 1.0, {0.0, 0.0}};  // centres 0.5 .. 3.5
  // source x = 10 + (world - 0.5) * 10 / 3 puts the centres 0.5 and 3.5 on 10 and 20.
  const AxisMap x{10.0 - 0.5 * 10.0 / 3.0, 10.0 / 3.0};
  const DriftField d = resample_drift(s, map, x, {}, "src");
  EXPECT_NEAR(d(0, 0).x, 1.0, 1e-12);
  EXPECT_NEAR(d(1, 0).x, 1.0 + 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(d(3, 0).x, 3.0, 1e-12);
}

TEST(DriftResample, PeriodicAxisWrapsAcrossTheSeam) {
  SampledDrift s;
  s.xs = {0.0, 90.0, 180.0, 270.0};
  s.ys = {0.0, 1.0};
  s.values = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}};
  s.x_period = 360.0;
  // One map cell whose centre maps to x = 315 (between 270 and 360 = 0) and one to -45.
  const GridGeometry map{2, 1, 1.0, {0.0, 0.0}};
  const DriftField d = resample_drift(s, map, {315.0 - 0.5 * 360.0, 360.0}, {0.5, 0.0}, "src");
  EXPECT_NEAR(d(0, 0).x, 1.5, 1e-12);  // 0.5 * 360 + 135 = 315 -> halfway 3 .. 0
  EXPECT_NEAR(d(1, 0).x, 1.5, 1e-12);  // 1.5 * 360 + 135 = 675 = 315 + 360
}

TEST(DriftResample, BadSourcesGiveClearErrors) {
  const GridGeometry map{5, 4, 2.0, {0.0, 0.0}};
  SampledDrift far = linear_source();
  far.xs = {100.0, 200.0, 300.0, 400.0};
  EXPECT_EQ(code_of([&] { resample_drift(far, map, {}, {}, "src"); }), ErrorCode::kInvalidProblem);
  SampledDrift unsorted = linear_source();
  unsorted.xs[2] = 0.0;
  EXPECT_EQ(code_of([&] { resample_drift(unsorted, map, {}, {}, "src"); }), ErrorCode::kFormat);
  SampledDrift short_values = linear_source();
  short_values.values.pop_back();
  EXPECT_EQ(code_of([&] { resample_drift(short_values, map, {}, {}, "src"); }), ErrorCode::kFormat);
  SampledDrift nan = linear_source();
  nan.values[3].y = std::nan("");
  EXPECT_EQ(code_of([&] { resample_drift(nan, map, {}, {}, "src"); }), ErrorCode::kInvalidMap);
}

}  // namespace
}  // namespace ghpf
