// SPDX-License-Identifier: Apache-2.0
// Sharper paths: the conductivity sigma = P^gamma in place of P in eq. (10).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/plan/drift_planner.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/potential.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

PotentialOptions with_gamma(double gamma, double floor = 0.0) {
  PotentialOptions o;
  o.gamma = gamma;
  o.floor = floor;
  o.solver_params.rel_tol = 1e-12;
  return o;
}

TEST(Gamma, OneIsTheFieldOfTodayBitForBit) {
  FitnessMap p = testing::obstacle_map(33, 27, 4, 0.15);
  p(1, 1) = p(30, 24) = 1.0;
  PotentialOptions plain;
  plain.solver_params.rel_tol = 1e-12;
  const Potential a = solve_potential(p, {1, 1}, {30, 24}, plain);
  const Potential b = solve_potential(p, {1, 1}, {30, 24}, with_gamma(1.0));
  ASSERT_EQ(a.v.size(), b.v.size());
  for (std::size_t c = 0; c < a.v.size(); ++c) {
    EXPECT_EQ(a.v.storage()[c], b.v.storage()[c]) << c;
    EXPECT_EQ(a.faces.east[c], b.faces.east[c]) << c;
    EXPECT_EQ(a.faces.north[c], b.faces.north[c]) << c;
  }
  const FitnessMap sigma = conductivity(p, 1.0, 0.0);
  for (std::size_t c = 0; c < p.size(); ++c) EXPECT_EQ(sigma.storage()[c], p.storage()[c]);
}

TEST(Gamma, TwoIsTheFieldOfTheSquaredMap) {
  FitnessMap p = testing::obstacle_map(41, 35, 7, 0.1);
  p(2, 3) = p(38, 30) = 1.0;
  FitnessMap squared = p;  // computed here, not by the library
  for (double& v : squared.storage()) v = v * v;
  const Potential sharp = solve_potential(p, {2, 3}, {38, 30}, with_gamma(2.0));
  const Potential plain = solve_potential(squared, {2, 3}, {38, 30}, with_gamma(1.0));
  double worst = 0.0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    EXPECT_EQ(sharp.state.storage()[c], plain.state.storage()[c]) << c;
    worst = std::max(worst, std::abs(sharp.v.storage()[c] - plain.v.storage()[c]));
  }
  EXPECT_LE(worst, 1e-9);
  // And the field is not that of P: gamma changed something.
  const Potential linear = solve_potential(p, {2, 3}, {38, 30}, with_gamma(1.0));
  double moved = 0.0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    moved = std::max(moved, std::abs(sharp.v.storage()[c] - linear.v.storage()[c]));
  }
  EXPECT_GT(moved, 1e-3);
}

// Two channels between the same ends, P = 0.9 (north) and 0.5 (south), split by a wall.
FitnessMap two_channels() {
  FitnessMap p = testing::uniform_map(40, 11, 1.0);
  for (int i = 5; i < 35; ++i) {
    p(i, 5) = 0.0;
    for (int j = 0; j < 5; ++j) p(i, j) = 0.5;
    for (int j = 6; j < 11; ++j) p(i, j) = 0.9;
  }
  return p;
}

// The share of the current through the east faces of column 20 that flows north of the wall.
double north_share(const Potential& pot) {
  const GridGeometry& g = pot.v.geometry();
  double north = 0.0;
  double total = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    const std::size_t c = g.index(20, j);
    const double flux = pot.faces.east[c] * (pot.v.storage()[c] - pot.v.storage()[c + 1]);
    total += flux;
    if (j > 5) north += flux;
  }
  return north / total;
}

TEST(Gamma, CurrentConcentratesInTheHighChannel) {
  const FitnessMap p = two_channels();
  double previous = 0.0;
  for (const double gamma : {1.0, 2.0, 4.0, 8.0}) {
    const double share = north_share(solve_potential(p, {2, 5}, {37, 5}, with_gamma(gamma)));
    // Two parallel conductors of equal shape would split it 0.9^g : 0.5^g; the open ends add a
    // spreading resistance in series with each channel (measured: 0.021 off at g = 2), which
    // pulls the share a little towards 1/2.
    const double parallel = std::pow(0.9, gamma) / (std::pow(0.9, gamma) + std::pow(0.5, gamma));
    EXPECT_NEAR(share, parallel, 0.05) << gamma;
    EXPECT_LE(share, parallel + 1e-12) << gamma;
    EXPECT_GT(share, previous) << gamma;
    previous = share;
  }
}

TEST(Gamma, RiskIsScoredOnTheUsersMap) {
  const FitnessMap p = testing::white_noise_map(30, 30, 5, 0.05);
  PlanOptions o;
  o.potential.gamma = 4.0;
  const PlanResult r = plan(p, {1.5, 1.5}, {27.5, 26.5}, o);
  ASSERT_TRUE(r.path.reached_goal());
  const PathMetrics on_p = evaluate_path(p, r.path.points);
  EXPECT_EQ(r.metrics.risk, on_p.risk);
  EXPECT_EQ(r.metrics.min_fitness, on_p.min_fitness);
}

TEST(Gamma, TinyPositivePStaysAdmissible) {
  // The only way from west to east is one cell of P = 1e-6; 1e-6^16 = 1e-96 would leave the
  // float range of the multigrid, so it is raised to kMinSharpenedConductivity.
  FitnessMap p = testing::uniform_map(21, 5, 1.0);
  for (int j = 0; j < 5; ++j) p(10, j) = 0.0;
  p(10, 2) = 1e-6;
  const FitnessMap sigma = conductivity(p, 16.0, 0.0);
  EXPECT_EQ(sigma(10, 2), kMinSharpenedConductivity);
  EXPECT_EQ(sigma(10, 1), 0.0);
  EXPECT_EQ(sigma(3, 3), 1.0);
  const Potential pot = solve_potential(p, {1, 2}, {19, 2}, with_gamma(16.0));
  EXPECT_EQ(pot.state(10, 2), CellState::kActive);
  EXPECT_GT(pot.v(5, 2), 0.999);
  EXPECT_LT(pot.v(15, 2), 0.001);
}

TEST(Gamma, FloorAppliesAfterGamma) {
  FitnessMap p = testing::uniform_map(4, 1, 0.1);
  p(0, 0) = 0.0;
  const FitnessMap sigma = conductivity(p, 2.0, 0.05);
  EXPECT_EQ(sigma(0, 0), 0.05);
  EXPECT_EQ(sigma(1, 0), 0.05);  // 0.1^2 = 0.01 < floor
}

ErrorCode error_of(double gamma) {
  try {
    conductivity(testing::uniform_map(3, 3), gamma, 0.0);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

TEST(Gamma, BadValuesAreUsageErrors) {
  for (const double g : {std::numeric_limits<double>::quiet_NaN(), 0.5, 0.0, -1.0, 16.5,
                         std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(error_of(g), ErrorCode::kUsage) << g;
  }
  try {
    solve_potential(testing::uniform_map(5, 5), {0, 0}, {4, 4}, with_gamma(0.9));
    FAIL() << "gamma 0.9 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos);
  }
}

TEST(Gamma, DriftRefusesGamma) {
  const FitnessMap p = testing::uniform_map(8, 8);
  DriftOptions o;
  o.potential.gamma = 2.0;
  try {
    solve_drift_potential(p, {0, 0}, {7, 7}, DriftField(p.geometry(), Vec2{0.1, 0.0}), o);
    FAIL() << "drift accepted gamma 2";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}

}  // namespace
}  // namespace ghpf
