// SPDX-License-Identifier: Apache-2.0
// The drift measures: heading-drift differential, eq. (13)-(14), the vehicle model.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "ghpf/metrics/drift_metrics.hpp"

namespace ghpf {
namespace {

const GridGeometry kMap{20, 20, 1.0, {0.0, 0.0}};
const std::vector<Vec2> kEastward = {{2.0, 10.0}, {6.0, 10.0}, {12.0, 10.0}};  // 10 m east

TEST(DriftMetrics, WithAcrossAndAgainstTheCurrent) {
  const double pi = std::numbers::pi;
  const auto with = evaluate_drift(drift_profile(uniform_drift(kMap, {1.0, 0.0}), kEastward));
  EXPECT_DOUBLE_EQ(with.length, 10.0);
  EXPECT_DOUBLE_EQ(with.harvesting_fraction, 1.0);
  EXPECT_NEAR(with.cost_u, 0.0, 1e-12);
  const auto profile = drift_profile(uniform_drift(kMap, {0.0, 1.0}), kEastward);
  ASSERT_EQ(profile.size(), 2u);
  EXPECT_NEAR(profile[0].s, 2.0, 1e-12);
  EXPECT_NEAR(profile[1].s, 7.0, 1e-12);
  EXPECT_NEAR(profile[0].difference, -pi / 2, 1e-12);  // heading 0, drift north
  const auto across = evaluate_drift(profile);
  EXPECT_DOUBLE_EQ(across.harvesting_fraction, 0.0);  // |difference| = pi/2 is not < pi/2
  EXPECT_NEAR(across.cost_u, 5.0, 1e-12);             // Fc = K/2 = 1/2 per metre
  const auto against_profile = drift_profile(uniform_drift(kMap, {-3.0, 0.0}), kEastward);
  EXPECT_NEAR(against_profile[0].difference, pi, 1e-12);  // 0 - pi, wrapped into (-pi, pi]
  const auto against = evaluate_drift(against_profile);
  EXPECT_NEAR(against.cost_u, 10.0, 1e-12);
  EXPECT_NEAR(against.mean_abs_difference, pi, 1e-12);
}

TEST(DriftMetrics, ZeroDriftHasNoAngle) {
  const auto profile = drift_profile(uniform_drift(kMap, {0.0, 0.0}), kEastward);
  EXPECT_TRUE(std::isnan(profile[0].difference));
  const auto m = evaluate_drift(profile);
  EXPECT_DOUBLE_EQ(m.harvesting_fraction, 0.0);
  EXPECT_NEAR(m.cost_u, 5.0, 1e-12);  // cos Theta := 0 where |Psi| = 0
  EXPECT_TRUE(std::isnan(m.mean_abs_difference));
}

TEST(DriftMetrics, GroundSpeedHandValues) {
  EXPECT_DOUBLE_EQ(ground_speed({1, 0}, {1, 0}, 2.0), 3.0);             // tail current
  EXPECT_DOUBLE_EQ(ground_speed({-1, 0}, {1, 0}, 2.0), 1.0);            // head current
  EXPECT_DOUBLE_EQ(ground_speed({0, 1}, {1, 0}, 2.0), std::sqrt(3.0));  // cross: crab angle
  EXPECT_TRUE(std::isnan(ground_speed({0, 1}, {3, 0}, 2.0)));           // cannot hold the track
  EXPECT_TRUE(std::isnan(ground_speed({-1, 0}, {2, 0}, 2.0)));          // stands still
}

TEST(DriftMetrics, TraverseTimeAndEnergy) {
  const VehicleModel vehicle{2.0, 0.5};
  const auto with = traverse(drift_profile(uniform_drift(kMap, {1.0, 0.0}), kEastward), vehicle);
  EXPECT_TRUE(with.feasible);
  EXPECT_NEAR(with.time_s, 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(with.still_time_s, 5.0, 1e-12);
  EXPECT_NEAR(with.energy_j, 0.5 * 8.0 * 10.0 / 3.0, 1e-12);
  const auto blocked =
      traverse(drift_profile(uniform_drift(kMap, {-2.5, 0.0}), kEastward), vehicle);
  EXPECT_FALSE(blocked.feasible);
  EXPECT_TRUE(std::isinf(blocked.time_s));
  EXPECT_NEAR(blocked.infeasible_length, 10.0, 1e-12);
}

}  // namespace
}  // namespace ghpf
