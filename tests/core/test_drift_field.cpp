// SPDX-License-Identifier: Apache-2.0
// Drift fields: generators and resampling against hand-computed values, on maps and in volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dimensions.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf {
namespace {

using testing::at;
using testing::BothDimensions;
using testing::cube;

template <class T>
class DriftFieldDims : public ::testing::Test {};
TYPED_TEST_SUITE(DriftFieldDims, BothDimensions);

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

TYPED_TEST(DriftFieldDims, UniformIsTheSameEverywhere) {
  constexpr int D = TypeParam::value;
  Vec<D> velocity = at<D>(0.5, -2.0);
  if constexpr (D == 3) velocity.z = 2.0;
  const BasicDriftField<D> d = uniform_drift(cube<D>(4), velocity);
  EXPECT_EQ(d.size(), cube<D>(4).cell_count());
  for (const Vec<D>& v : d.values()) EXPECT_EQ(v, velocity);
  EXPECT_DOUBLE_EQ(max_speed(d), D == 2 ? std::hypot(0.5, 2.0) : 2.0 * std::sqrt(2.0 + 1.0 / 16));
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

TEST(DriftField, VortexInAVolumeTurnsEveryLayerLikeTheMap) {
  // About the vertical axis through the centre: each layer is the map's vortex (bit for bit, the
  // same arithmetic), no vertical component, R from the shorter horizontal side (8 cells).
  VolumeGeometry v{};
  v.nx = 10;
  v.ny = 8;
  v.nz = 3;
  v.resolution = 0.5;
  v.origin = {-1.0, 2.0, 7.0};
  const GridGeometry m{10, 8, 0.5, {-1.0, 2.0}};
  const VolumeDriftField d3 = vortex_drift(v, Rotation::kClockwise, 3.0);
  const DriftField d2 = vortex_drift(m, Rotation::kClockwise, 3.0);
  for (int k = 0; k < v.nz; ++k) {
    for (int j = 0; j < v.ny; ++j) {
      for (int i = 0; i < v.nx; ++i) {
        EXPECT_EQ(d3(i, j, k).x, d2(i, j).x);
        EXPECT_EQ(d3(i, j, k).y, d2(i, j).y);
        EXPECT_EQ(d3(i, j, k).z, 0.0);
      }
    }
  }
  // R = 2 m, omega = -1.5 1/s: voxel (9, 4, 1) sits at r = (2.25, 0.25) m from the axis.
  EXPECT_NEAR(d3(9, 4, 1).x, 1.5 * 0.25, 1e-12);
  EXPECT_NEAR(d3(9, 4, 1).y, -1.5 * 2.25, 1e-12);
}

TYPED_TEST(DriftFieldDims, SmoothingAnImpulseGivesTheProductKernel) {
  // sigma = 1 cell: per axis the kernel is exp(-t^2/2) / (1 + 2 (e^-0.5 + e^-2 + e^-4.5)) for
  // |t| <= 3, so the centre of a smoothed unit impulse is that normaliser to the power -D and a
  // neighbour along any axis e^-0.5 of it.
  constexpr int D = TypeParam::value;
  const Geometry<D> g = cube<D>(D == 2 ? 21 : 13);
  std::vector<double> a(g.cell_count(), 0.0);
  const Index<D> middle = testing::corner<D>(g.nx / 2);
  a[g.index(middle)] = 1.0;
  const std::vector<double> s = gaussian_smooth(a, g, 1.0);
  const double centre =
      std::pow(1.0 + 2.0 * (std::exp(-0.5) + std::exp(-2.0) + std::exp(-4.5)), -D);
  EXPECT_NEAR(s[g.index(middle)], centre, 1e-12);
  for (int axis = 0; axis < D; ++axis) {
    Index<D> next = middle;
    next[axis] += 1;
    EXPECT_NEAR(s[g.index(next)], centre * std::exp(-0.5), 1e-12) << axis;
    next[axis] += 3;
    EXPECT_DOUBLE_EQ(s[g.index(next)], 0.0) << axis;  // beyond 3 sigma
  }
  double sum = 0.0;
  for (double v : s) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);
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

TYPED_TEST(DriftFieldDims, RandomIsReproducibleScaledAndCorrelated) {
  constexpr int D = TypeParam::value;
  const Geometry<D> g = cube<D>(D == 2 ? 128 : 64);
  const BasicDriftField<D> a = random_drift(g, 42, 8.0);
  const BasicDriftField<D> b = random_drift(g, 42, 8.0);
  const BasicDriftField<D> c = random_drift(g, 43, 8.0);
  EXPECT_EQ(a.storage(), b.storage());
  EXPECT_NE(a.storage(), c.storage());
  EXPECT_NEAR(max_speed(a), 1.0, 1e-12);
  // Correlation at lag r should be exp(-r^2 / L^2), along every axis and for every component.
  auto correlation = [&](int component, int axis, int lag) {
    double sxy = 0.0, sxx = 0.0, mean = 0.0;
    for (const Vec<D>& v : a.values()) mean += v[component];
    mean /= static_cast<double>(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      Index<D> cell = g.cell_of_index(k);
      cell[axis] += lag;
      if (!g.contains(cell)) continue;
      const double x = a.storage()[k][component] - mean;
      sxy += x * (a[cell][component] - mean);
      sxx += x * x;
    }
    return sxy / sxx;
  };
  // One sample of a few hundred eddies is noisy: the mean over components and axes is held to
  // the rule, each of them to the short lag (every axis is smoothed, every component drawn).
  auto mean_correlation = [&](int lag) {
    double sum = 0.0;
    for (int component = 0; component < D; ++component) {
      for (int axis = 0; axis < D; ++axis) sum += correlation(component, axis, lag);
    }
    return sum / (D * D);
  };
  EXPECT_NEAR(mean_correlation(4), std::exp(-0.25), 0.1);
  EXPECT_NEAR(mean_correlation(8), std::exp(-1.0), 0.1);
  EXPECT_NEAR(mean_correlation(20), 0.0, 0.15);
  for (int component = 0; component < D; ++component) {
    for (int axis = 0; axis < D; ++axis) {
      EXPECT_NEAR(correlation(component, axis, 4), std::exp(-0.25), 0.15) << component << axis;
    }
  }
}

TEST(DriftField, DefaultCorrelationIsATenthOfTheShorterHorizontalSide) {
  EXPECT_DOUBLE_EQ(default_correlation_length(GridGeometry{40, 20, 2.0, {}}), 4.0);
  VolumeGeometry v{};
  v.nx = 40;
  v.ny = 20;
  v.nz = 5;
  v.resolution = 2.0;
  EXPECT_DOUBLE_EQ(default_correlation_length(v), 4.0);
}

TYPED_TEST(DriftFieldDims, ValidateNamesTheBadCell) {
  constexpr int D = TypeParam::value;
  BasicDriftField<D> d = uniform_drift(cube<D>(3), at<D>(1.0, 0.0));
  Index<D> bad{};
  bad.i = 2;
  bad.j = 1;
  d[bad].y = std::nan("");
  try {
    validate_drift(d, "x.npy");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidMap);
    const std::string where =
        D == 2 ? "x.npy: drift at cell (2, 1) " : "x.npy: drift at voxel (2, 1, 0) ";
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

TYPED_TEST(DriftFieldDims, DriftAtReproducesALinearFieldExactly) {
  // Psi = A x + b sampled at the cell centres: bi-/trilinear interpolation between the centres
  // is exact for it; in the outer half cells (and outside) the edge value holds.
  constexpr int D = TypeParam::value;
  Geometry<D> g = cube<D>(5, 0.5);
  g.ny = 7;
  g.origin = at<D>(-2.0, 3.0);
  if constexpr (D == 3) g.origin.z = 1.0;
  auto linear = [](const Vec<D>& x) {
    Vec<D> v{};
    for (int a = 0; a < D; ++a) {
      v[a] = 0.25 * a - 1.0;
      for (int b = 0; b < D; ++b) v[a] += (1.0 + a - 2.0 * b + a * b) * x[b];
    }
    return v;
  };
  BasicDriftField<D> d(g);
  for (std::size_t k = 0; k < d.size(); ++k)
    d.storage()[k] = linear(g.cell_center(g.cell_of_index(k)));
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Vec<D> x{};
    Vec<D> clamped{};
    for (int a = 0; a < D; ++a) {
      // From a cell beyond the lower edge to one beyond the upper edge.
      const double lo = g.origin[a] - g.resolution;
      const double hi = g.upper_corner()[a] + g.resolution;
      x[a] = std::uniform_real_distribution<double>(lo, hi)(rng);
      clamped[a] = std::clamp(x[a], g.origin[a] + 0.5 * g.resolution,
                              g.upper_corner()[a] - 0.5 * g.resolution);
    }
    const Vec<D> got = drift_at(d, x);
    const Vec<D> want = linear(clamped);
    for (int a = 0; a < D; ++a) EXPECT_NEAR(got[a], want[a], 1e-12) << trial << " " << a;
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
