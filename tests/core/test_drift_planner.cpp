// SPDX-License-Identifier: Apache-2.0
// The drift-sensitive GHPF, eq. (15)-(17): reduction to eq. (10), the fixed point, obstacles,
// the degenerate cases, and paths that ride the current; on maps and in volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/dimensions.hpp"
#include "core/field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/drift_metrics.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/plan/drift_planner.hpp"

namespace ghpf {
namespace {

using testing::at;
using testing::BothDimensions;
using testing::corner;
using testing::cube;
using testing::point;

// The side of the test box: 40 cells on a map, 16 voxels in a volume.
template <int D>
constexpr int kN = D == 2 ? 40 : 16;

template <int D>
Fitness<D> open_box(int n = kN<D>) {
  return Fitness<D>(cube<D>(n), 1.0);
}

// The box with a square (cubic) obstruction (P = 0) in the middle, as in Fig. 20 (right) and
// Fig. 24.
template <int D>
Fitness<D> box_with_obstruction(int n = kN<D>) {
  Fitness<D> p = open_box<D>(n);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Index<D> c = p.geometry().cell_of_index(k);
    bool inside = true;
    for (int axis = 0; axis < D; ++axis)
      inside = inside && c[axis] >= 2 * n / 5 && c[axis] < 3 * n / 5;
    if (inside) p.storage()[k] = 0.0;
  }
  return p;
}

// The corners of the standard problem: 3 cells in from the lower and from the upper corner.
template <int D>
Index<D> low_cell() {
  return corner<D>(3);
}
template <int D>
Index<D> high_cell() {
  return corner<D>(kN<D> - 4);
}

template <class T>
class DriftDims : public ::testing::Test {};
TYPED_TEST_SUITE(DriftDims, BothDimensions);

template <int D>
double max_difference(const Field<double, D>& a, const Field<double, D>& b) {
  double m = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    m = std::max(m, std::fabs(a.storage()[c] - b.storage()[c]));
  }
  return m;
}

TYPED_TEST(DriftDims, UtilityHandValuesAndDegenerateCases) {
  constexpr int D = TypeParam::value;
  auto h = [](double x, double y) { return at<D>(x, y); };
  const double m = 0.2;
  EXPECT_DOUBLE_EQ(drift_utility(h(1, 0), h(3, 0), 0.0, 0.0, m), 1.0);  // with the drift
  EXPECT_DOUBLE_EQ(drift_utility(h(1, 0), h(-3, 0), 0.0, 0.0, m), m);   // against it
  EXPECT_DOUBLE_EQ(drift_utility(h(0, 2), h(3, 0), 0.0, 0.0, m), 0.6);  // across: (1 + m) / 2
  EXPECT_DOUBLE_EQ(drift_utility(h(1, 0), h(0, 0), 0.0, 0.0, m), 0.6);  // |Psi| = 0
  EXPECT_DOUBLE_EQ(drift_utility(h(0, 0), h(1, 0), 0.0, 0.0, m), 0.6);  // |grad V| = 0
  EXPECT_DOUBLE_EQ(drift_utility(h(0, 0), h(0, 0), 0.0, 0.0, m), 0.6);
  // The regularisation fades the angle out below eps: |u| = eps halves cos Theta's weight.
  EXPECT_NEAR(drift_utility(h(1e-3, 0), h(1, 0), 1e-3, 0.0, m),
              m + (1 - m) * 0.5 * (1 + 1 / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(drift_utility(h(1, 0), h(1e-9, 0), 1e-3, 1e-3, m), 0.6, 1e-6);
  if constexpr (D == 3) {
    // The angle in space: climbing in an updraft, and across a horizontal current.
    EXPECT_DOUBLE_EQ(drift_utility(Vec3{0, 0, 2}, Vec3{0, 0, 1}, 0.0, 0.0, m), 1.0);
    EXPECT_DOUBLE_EQ(drift_utility(Vec3{0, 0, 2}, Vec3{0, 0, -1}, 0.0, 0.0, m), m);
    EXPECT_DOUBLE_EQ(drift_utility(Vec3{0, 0, 2}, Vec3{0, 1, 0}, 0.0, 0.0, m), 0.6);
    EXPECT_NEAR(drift_utility(Vec3{1, 1, 0}, Vec3{1, 1, std::sqrt(2.0)}, 0.0, 0.0, m),
                m + (1 - m) * 0.5 * (1 + std::cos(std::numbers::pi / 4)), 1e-12);
  }
}

TYPED_TEST(DriftDims, ZeroDriftIsThePlainGhpf) {
  constexpr int D = TypeParam::value;
  const Fitness<D> p = box_with_obstruction<D>();
  const BasicDriftField<D> none = uniform_drift(p.geometry(), Vec<D>{});
  const BasicDriftPotential<D> d = solve_drift_potential(p, low_cell<D>(), high_cell<D>(), none);
  const BasicPotential<D> plain = solve_potential(p, low_cell<D>(), high_cell<D>());
  EXPECT_TRUE(d.report.converged);
  EXPECT_EQ(d.report.outer_iterations, 0);
  EXPECT_LE(max_difference(d.potential.v, plain.v), 1e-9);
  EXPECT_LE(testing::independent_relative_residual(p, d.potential), 1e-9);
}

TYPED_TEST(DriftDims, ReturnsAFixedPointOfEquation17) {
  // Check the fixed point independently: P from the returned V, one cold linear solve of eq.
  // (10) on it to 1e-12, and the two fields must agree.
  constexpr int D = TypeParam::value;
  const Fitness<D> p = box_with_obstruction<D>();
  const BasicDriftField<D> vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise, 1.0);
  const BasicDriftPotential<D> d = solve_drift_potential(p, low_cell<D>(), high_cell<D>(), vortex);
  ASSERT_TRUE(d.report.converged);
  EXPECT_LE(d.report.residual, 1e-6);
  EXPECT_GT(d.report.outer_iterations, 0);
  EXPECT_EQ(d.report.history.size(), static_cast<std::size_t>(d.report.outer_iterations + 1));
  const Field<double, D> utility = drift_utility_field(d.potential, vortex, 0.2);
  EXPECT_LE(max_difference(utility, d.utility), 0.0);
  Fitness<D> effective = p;
  for (std::size_t c = 0; c < p.size(); ++c) effective.storage()[c] *= utility.storage()[c];
  PotentialOptions tight;
  tight.solver_params.rel_tol = 1e-12;
  const BasicPotential<D> again = solve_potential(effective, low_cell<D>(), high_cell<D>(), tight);
  EXPECT_LE(max_difference(again.v, d.potential.v), 1e-4);
  EXPECT_LE(testing::independent_relative_residual(effective, d.potential), 2e-6);
  // And the drift changed the field: it is not the blind one.
  EXPECT_GT(max_difference(d.blind.v, d.potential.v), 1e-2);
}

TYPED_TEST(DriftDims, ObstaclesKeepPZeroAndAreNeverEntered) {
  constexpr int D = TypeParam::value;
  const Fitness<D> p = box_with_obstruction<D>();
  const double correlation = D == 2 ? 6.0 : 3.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const BasicDriftField<D> drift = random_drift(p.geometry(), seed, correlation);
    const BasicDriftPlanResult<D> r =
        plan_with_drift(p, point<D>(3.5), point<D>(kN<D> - 3.5), drift);
    ASSERT_TRUE(r.report.converged) << seed;
    ASSERT_TRUE(r.aware.path.reached_goal()) << seed;
    EXPECT_GT(r.aware.metrics.min_fitness, 0.0) << seed;
    EXPECT_TRUE(std::isfinite(r.aware.metrics.risk)) << seed;
    for (std::size_t c = 0; c < p.size(); ++c) {
      if (p.storage()[c] > 0.0) continue;
      EXPECT_EQ(r.utility.storage()[c], 0.0);
      for (int axis = 0; axis < D; ++axis) EXPECT_EQ(r.aware.potential.faces.along(axis)[c], 0.0);
      EXPECT_EQ(r.aware.potential.v.storage()[c], 1.0);
    }
  }
}

TEST(DriftPlanner, ConvergesOnThePaperExamples) {
  struct Case {
    const char* name;
    FitnessMap p;
    DriftField drift;
  };
  const FitnessMap open = open_box<2>();
  const FitnessMap blocked = box_with_obstruction<2>();
  const Case cases[] = {
      {"fig20_ccw", open, vortex_drift(open.geometry(), Rotation::kCounterClockwise)},
      {"fig20_ccw_obstruction", blocked,
       vortex_drift(blocked.geometry(), Rotation::kCounterClockwise)},
      {"fig20_cw", open, vortex_drift(open.geometry(), Rotation::kClockwise)},
      {"fig21_random", open, random_drift(open.geometry(), 21, 0.0)},
      {"fig24_random_obstacle", blocked, random_drift(blocked.geometry(), 24, 0.0)},
  };
  for (const Case& c : cases) {
    const DriftPotential d = solve_drift_potential(c.p, low_cell<2>(), high_cell<2>(), c.drift);
    EXPECT_TRUE(d.report.converged) << c.name;
    EXPECT_LE(d.report.residual, 1e-6) << c.name;
    EXPECT_LE(d.report.outer_iterations, 30) << c.name;
    EXPECT_LE(testing::independent_relative_residual(
                  [&] {
                    FitnessMap e = c.p;
                    for (std::size_t k = 0; k < e.size(); ++k)
                      e.storage()[k] *= d.utility.storage()[k];
                    return e;
                  }(),
                  d.potential),
              2e-6)
        << c.name;
  }
}

TEST(DriftPlanner, VortexPathRidesTheCurrent) {
  // Fig. 20: from the south-west to the north-east corner in a ccw vortex. The blind path is the
  // diagonal, everywhere across the current; the drift-aware one swings through the south-east
  // where the ccw flow runs east, then north.
  const FitnessMap p = open_box<2>();
  const DriftField vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise);
  const DriftPlanResult r = plan_with_drift(p, {4.0, 4.0}, {36.0, 36.0}, vortex);
  const DriftPathMetrics aware = evaluate_drift(drift_profile(vortex, r.aware.path.points));
  const DriftPathMetrics blind = evaluate_drift(drift_profile(vortex, r.blind.path.points));
  EXPECT_LT(aware.cost_u / aware.length, 0.6 * blind.cost_u / blind.length);
  EXPECT_GT(aware.harvesting_fraction, 0.95);
  const VehicleModel vehicle{2.0, 1.0};
  EXPECT_LT(traverse(drift_profile(vortex, r.aware.path.points), vehicle).time_s,
            traverse(drift_profile(vortex, r.blind.path.points), vehicle).time_s);
  // Below the diagonal: the swing through the south-east.
  int below = 0;
  for (const Vec2 q : r.aware.path.points) below += q.y < q.x - 1.0;
  EXPECT_GT(below, static_cast<int>(r.aware.path.points.size()) / 2);
}

TEST(DriftPlanner, UniformCurrentBendsThePath) {
  // A current to the north across a west-to-east problem: the blind path is straight, at
  // pi/2 to the drift all along. The drift-aware one leaves with the current (north of the
  // line) and arrives with it (from the south), and its heading agrees with the drift more.
  const FitnessMap p = open_box<2>();
  const DriftField north = uniform_drift(p.geometry(), {0.0, 1.0});
  const DriftPlanResult r = plan_with_drift(p, {4.5, 20.5}, {36.5, 20.5}, north);
  ASSERT_TRUE(r.report.converged);
  const auto& path = r.aware.path.points;
  const std::size_t n = path.size();
  double early = -1e9, late = 1e9;
  for (std::size_t k = 0; k < n / 3; ++k) early = std::max(early, path[k].y);
  for (std::size_t k = 2 * n / 3; k < n; ++k) late = std::min(late, path[k].y);
  EXPECT_GT(early, 21.5);
  EXPECT_LT(late, 19.5);
  for (const Vec2 q : r.blind.path.points) EXPECT_NEAR(q.y, 20.5, 0.25);  // straight, but for
  // the map's own asymmetry (40 rows, the line is not the middle)
  const DriftPathMetrics aware = evaluate_drift(drift_profile(north, path));
  const DriftPathMetrics blind = evaluate_drift(drift_profile(north, r.blind.path.points));
  EXPECT_LT(aware.mean_abs_difference, blind.mean_abs_difference);
  // And in a uniform current the straight line is the fastest track (Zermelo): the bend costs
  // time. The model says so rather than flattering the planner.
  const VehicleModel vehicle{2.0, 1.0};
  EXPECT_GT(traverse(drift_profile(north, path), vehicle).time_s,
            traverse(drift_profile(north, r.blind.path.points), vehicle).time_s);
}

// Psi . t along the path, per metre: the drift the motion harvests (negative: it fights it).
double mean_along_track(const std::vector<VolumeDriftSample>& profile) {
  double along = 0.0;
  double length = 0.0;
  for (const VolumeDriftSample& s : profile) {
    along += dot(s.drift, s.direction) * s.length;
    length += s.length;
  }
  return along / length;
}

TEST(DriftPlanner, AVolumePathRisesIntoAJetAlongItsWay) {
  // A jet along +x above the problem (Psi = (ramp(z), 0, 0), 0 below z = 6, 1 m/s from z = 9 up)
  // and a block (P = 0) in the middle of the lower layers, from west to east at z = 3.5. The
  // blind path hops over the block; the drift-aware one climbs further into the jet, so more of
  // its length moves with the current and it harvests more of it per metre (eq. 13-14), and a
  // vehicle riding it arrives sooner. (In a uniform current the along-track integral of Psi is
  // Psi . (goal - start) for every path, so a jet is the honest 3D test of eq. 17.)
  VolumeGeometry g{};
  g.nx = 24;
  g.ny = 12;
  g.nz = 12;
  FitnessVolume p(g, 1.0);
  for (int k = 2; k < 6; ++k) {
    for (int j = 4; j < 8; ++j) {
      for (int i = 10; i < 14; ++i) p(i, j, k) = 0.0;
    }
  }
  VolumeDriftField jet(g);
  for (std::size_t c = 0; c < jet.size(); ++c) {
    const double z = g.cell_center(g.cell_of_index(c)).z;
    jet.storage()[c] = {std::clamp((z - 6.0) / 3.0, 0.0, 1.0), 0.0, 0.0};
  }
  const Vec3 start{2.5, 6.0, 3.5};
  const Vec3 goal{21.5, 6.0, 3.5};
  const VolumeDriftPlanResult r = plan_with_drift(p, start, goal, jet);
  ASSERT_TRUE(r.report.converged);
  ASSERT_TRUE(r.aware.path.reached_goal());
  ASSERT_TRUE(r.blind.path.reached_goal());
  EXPECT_GT(r.aware.metrics.min_fitness, 0.0);  // never into the block
  EXPECT_TRUE(std::isfinite(r.aware.metrics.risk));
  EXPECT_LE(norm(r.aware.path.points.back() - goal), 1e-9);
  const auto aware_profile = drift_profile(jet, r.aware.path.points);
  const auto blind_profile = drift_profile(jet, r.blind.path.points);
  EXPECT_GT(mean_along_track(aware_profile), mean_along_track(blind_profile) + 0.05);
  const DriftPathMetrics aware = evaluate_drift(aware_profile);
  const DriftPathMetrics blind = evaluate_drift(blind_profile);
  EXPECT_GT(aware.harvesting_fraction, blind.harvesting_fraction + 0.05);
  EXPECT_LT(aware.cost_u / aware.length, blind.cost_u / blind.length);
  const VehicleModel vehicle{2.0, 1.0};
  EXPECT_LT(traverse(aware_profile, vehicle).time_s, traverse(blind_profile, vehicle).time_s);
  auto highest = [](const std::vector<Vec3>& path) {
    double z = 0.0;
    for (const Vec3& q : path) z = std::max(z, q.z);
    return z;
  };
  EXPECT_GT(highest(r.aware.path.points), highest(r.blind.path.points) + 0.3);
}

TYPED_TEST(DriftDims, NotConvergingIsAClearError) {
  constexpr int D = TypeParam::value;
  const Fitness<D> p = open_box<D>();
  const BasicDriftField<D> vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise);
  DriftOptions options;
  options.max_outer = 1;
  try {
    solve_drift_potential(p, low_cell<D>(), high_cell<D>(), vortex, options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotConverged);
    EXPECT_NE(std::string(e.what()).find("drift iteration did not converge"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("after 1 outer iterations"), std::string::npos);
  }
}

TYPED_TEST(DriftDims, BadOptionsAndGridsAreUsageErrors) {
  constexpr int D = TypeParam::value;
  const Fitness<D> p = open_box<D>();
  const BasicDriftField<D> small = uniform_drift(cube<D>(10), at<D>(1.0, 0.0));
  try {
    solve_drift_potential(p, low_cell<D>(), high_cell<D>(), small);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
    const std::string grid = D == 2 ? "drift grid 10 x 10 does not match the map grid 40 x 40"
                                    : "drift grid 10 x 10 x 10 does not match the volume grid "
                                      "16 x 16 x 16";
    EXPECT_NE(std::string(e.what()).find(grid), std::string::npos) << e.what();
  }
  DriftOptions bad;
  bad.min_utility = 0.0;
  const BasicDriftField<D> d = uniform_drift(p.geometry(), at<D>(1.0, 0.0));
  try {
    solve_drift_potential(p, low_cell<D>(), high_cell<D>(), d, bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}

TEST(DriftPlanner, PlainPicardConvergesToo) {
  // Anderson acceleration is a speed-up, not a crutch: without it the same fixed point is found.
  const FitnessMap p = box_with_obstruction<2>();
  const DriftField vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise);
  DriftOptions plain;
  plain.anderson_depth = 0;
  plain.max_outer = 200;
  const DriftPotential a = solve_drift_potential(p, low_cell<2>(), high_cell<2>(), vortex, plain);
  const DriftPotential b = solve_drift_potential(p, low_cell<2>(), high_cell<2>(), vortex);
  ASSERT_TRUE(a.report.converged);
  EXPECT_GT(a.report.outer_iterations, b.report.outer_iterations);
  EXPECT_LE(max_difference(a.potential.v, b.potential.v), 1e-4);
}

}  // namespace
}  // namespace ghpf
