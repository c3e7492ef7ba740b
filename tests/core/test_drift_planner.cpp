// SPDX-License-Identifier: Apache-2.0
// The drift-sensitive GHPF, eq. (15)-(17): reduction to eq. (10), the fixed point, obstacles,
// the degenerate cases, and paths that ride the current.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/drift_metrics.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/plan/drift_planner.hpp"

namespace ghpf {
namespace {

constexpr int kN = 40;

FitnessMap open_box(int n = kN) {
  return FitnessMap(GridGeometry{n, n, 1.0, {0.0, 0.0}}, 1.0);
}

// The box with a square obstruction (P = 0) in the middle, as in Fig. 20 (right) and Fig. 24.
FitnessMap box_with_obstruction(int n = kN) {
  FitnessMap p = open_box(n);
  for (int j = 2 * n / 5; j < 3 * n / 5; ++j) {
    for (int i = 2 * n / 5; i < 3 * n / 5; ++i) p(i, j) = 0.0;
  }
  return p;
}

double max_difference(const Field<double>& a, const Field<double>& b) {
  double m = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    m = std::max(m, std::fabs(a.storage()[c] - b.storage()[c]));
  }
  return m;
}

TEST(DriftUtility, HandValuesAndDegenerateCases) {
  const double m = 0.2;
  EXPECT_DOUBLE_EQ(drift_utility({1, 0}, {3, 0}, 0.0, 0.0, m), 1.0);  // with the drift
  EXPECT_DOUBLE_EQ(drift_utility({1, 0}, {-3, 0}, 0.0, 0.0, m), m);   // against it
  EXPECT_DOUBLE_EQ(drift_utility({0, 2}, {3, 0}, 0.0, 0.0, m), 0.6);  // across: (1 + m) / 2
  EXPECT_DOUBLE_EQ(drift_utility({1, 0}, {0, 0}, 0.0, 0.0, m), 0.6);  // |Psi| = 0
  EXPECT_DOUBLE_EQ(drift_utility({0, 0}, {1, 0}, 0.0, 0.0, m), 0.6);  // |grad V| = 0
  EXPECT_DOUBLE_EQ(drift_utility({0, 0}, {0, 0}, 0.0, 0.0, m), 0.6);
  // The regularisation fades the angle out below eps: |u| = eps halves cos Theta's weight.
  EXPECT_NEAR(drift_utility({1e-3, 0}, {1, 0}, 1e-3, 0.0, m),
              m + (1 - m) * 0.5 * (1 + 1 / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(drift_utility({1, 0}, {1e-9, 0}, 1e-3, 1e-3, m), 0.6, 1e-6);
}

TEST(DriftPlanner, ZeroDriftIsThePlainGhpf) {
  const FitnessMap p = box_with_obstruction();
  const DriftField none = uniform_drift(p.geometry(), {0.0, 0.0});
  const DriftPotential d = solve_drift_potential(p, {3, 3}, {36, 36}, none);
  const Potential plain = solve_potential(p, {3, 3}, {36, 36});
  EXPECT_TRUE(d.report.converged);
  EXPECT_EQ(d.report.outer_iterations, 0);
  EXPECT_LE(max_difference(d.potential.v, plain.v), 1e-9);
  EXPECT_LE(testing::independent_relative_residual(p, d.potential), 1e-9);
}

TEST(DriftPlanner, ReturnsAFixedPointOfEquation17) {
  // Check the fixed point independently: P from the returned V, one cold linear solve of eq.
  // (10) on it to 1e-12, and the two fields must agree.
  const FitnessMap p = box_with_obstruction();
  const DriftField vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise, 1.0);
  const DriftPotential d = solve_drift_potential(p, {3, 3}, {36, 36}, vortex);
  ASSERT_TRUE(d.report.converged);
  EXPECT_LE(d.report.residual, 1e-6);
  EXPECT_GT(d.report.outer_iterations, 0);
  EXPECT_EQ(d.report.history.size(), static_cast<std::size_t>(d.report.outer_iterations + 1));
  const Field<double> utility = drift_utility_field(d.potential, vortex, 0.2);
  EXPECT_LE(max_difference(utility, d.utility), 0.0);
  FitnessMap effective = p;
  for (std::size_t c = 0; c < p.size(); ++c) effective.storage()[c] *= utility.storage()[c];
  PotentialOptions tight;
  tight.solver_params.rel_tol = 1e-12;
  const Potential again = solve_potential(effective, {3, 3}, {36, 36}, tight);
  EXPECT_LE(max_difference(again.v, d.potential.v), 1e-4);
  EXPECT_LE(testing::independent_relative_residual(effective, d.potential), 2e-6);
  // And the drift changed the field: it is not the blind one.
  EXPECT_GT(max_difference(d.blind.v, d.potential.v), 1e-2);
}

TEST(DriftPlanner, ObstaclesKeepPZeroAndAreNeverEntered) {
  const FitnessMap p = box_with_obstruction();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const DriftField drift = random_drift(p.geometry(), seed, 6.0);
    const DriftPlanResult r = plan_with_drift(p, {3.5, 3.5}, {36.5, 36.5}, drift);
    ASSERT_TRUE(r.report.converged) << seed;
    ASSERT_TRUE(r.aware.path.reached_goal()) << seed;
    EXPECT_GT(r.aware.metrics.min_fitness, 0.0) << seed;
    EXPECT_TRUE(std::isfinite(r.aware.metrics.risk)) << seed;
    for (std::size_t c = 0; c < p.size(); ++c) {
      if (p.storage()[c] > 0.0) continue;
      EXPECT_EQ(r.utility.storage()[c], 0.0);
      EXPECT_EQ(r.aware.potential.faces.east[c], 0.0);
      EXPECT_EQ(r.aware.potential.faces.north[c], 0.0);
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
  const FitnessMap open = open_box();
  const FitnessMap blocked = box_with_obstruction();
  const Case cases[] = {
      {"fig20_ccw", open, vortex_drift(open.geometry(), Rotation::kCounterClockwise)},
      {"fig20_ccw_obstruction", blocked,
       vortex_drift(blocked.geometry(), Rotation::kCounterClockwise)},
      {"fig20_cw", open, vortex_drift(open.geometry(), Rotation::kClockwise)},
      {"fig21_random", open, random_drift(open.geometry(), 21, 0.0)},
      {"fig24_random_obstacle", blocked, random_drift(blocked.geometry(), 24, 0.0)},
  };
  for (const Case& c : cases) {
    const DriftPotential d = solve_drift_potential(c.p, {3, 3}, {36, 36}, c.drift);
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
  const FitnessMap p = open_box();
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
  const FitnessMap p = open_box();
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

TEST(DriftPlanner, NotConvergingIsAClearError) {
  const FitnessMap p = open_box();
  const DriftField vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise);
  DriftOptions options;
  options.max_outer = 1;
  try {
    solve_drift_potential(p, {3, 3}, {36, 36}, vortex, options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotConverged);
    EXPECT_NE(std::string(e.what()).find("drift iteration did not converge"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("after 1 outer iterations"), std::string::npos);
  }
}

TEST(DriftPlanner, BadOptionsAndGridsAreUsageErrors) {
  const FitnessMap p = open_box();
  const DriftField small = uniform_drift(GridGeometry{10, 10, 1.0, {}}, {1.0, 0.0});
  EXPECT_THROW(solve_drift_potential(p, {3, 3}, {36, 36}, small), Error);
  DriftOptions bad;
  bad.min_utility = 0.0;
  const DriftField d = uniform_drift(p.geometry(), {1.0, 0.0});
  try {
    solve_drift_potential(p, {3, 3}, {36, 36}, d, bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}

TEST(DriftPlanner, PlainPicardConvergesToo) {
  // Anderson acceleration is a speed-up, not a crutch: without it the same fixed point is found.
  const FitnessMap p = box_with_obstruction();
  const DriftField vortex = vortex_drift(p.geometry(), Rotation::kCounterClockwise);
  DriftOptions plain;
  plain.anderson_depth = 0;
  plain.max_outer = 200;
  const DriftPotential a = solve_drift_potential(p, {3, 3}, {36, 36}, vortex, plain);
  const DriftPotential b = solve_drift_potential(p, {3, 3}, {36, 36}, vortex);
  ASSERT_TRUE(a.report.converged);
  EXPECT_GT(a.report.outer_iterations, b.report.outer_iterations);
  EXPECT_LE(max_difference(a.potential.v, b.potential.v), 1e-4);
}

}  // namespace
}  // namespace ghpf
