// SPDX-License-Identifier: Apache-2.0
// The drift measures: heading-drift differential, eq. (13)-(14), the vehicle model; on maps and
// in volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dimensions.hpp"
#include "ghpf/metrics/drift_metrics.hpp"

namespace ghpf {
namespace {

using testing::at;
using testing::BothDimensions;
using testing::cube;

template <class T>
class DriftMetricsDims : public ::testing::Test {};
TYPED_TEST_SUITE(DriftMetricsDims, BothDimensions);

// 10 m east in the middle of a 20-cell cube.
template <int D>
std::vector<Vec<D>> eastward() {
  return {at<D>(2.0, 10.0, 10.0), at<D>(6.0, 10.0, 10.0), at<D>(12.0, 10.0, 10.0)};
}

template <int D>
std::vector<BasicDriftSample<D>> profile_in(const Vec<D>& current) {
  return drift_profile(uniform_drift(cube<D>(20), current), eastward<D>());
}

TYPED_TEST(DriftMetricsDims, WithAcrossAndAgainstTheCurrent) {
  constexpr int D = TypeParam::value;
  const double pi = std::numbers::pi;
  const auto with = evaluate_drift(profile_in(at<D>(1.0, 0.0)));
  EXPECT_DOUBLE_EQ(with.length, 10.0);
  EXPECT_DOUBLE_EQ(with.harvesting_fraction, 1.0);
  EXPECT_NEAR(with.cost_u, 0.0, 1e-12);
  const auto profile = profile_in(at<D>(0.0, 1.0));
  ASSERT_EQ(profile.size(), 2u);
  EXPECT_NEAR(profile[0].s, 2.0, 1e-12);
  EXPECT_NEAR(profile[1].s, 7.0, 1e-12);
  // Heading 0, drift north: -pi/2 on a map (signed), pi/2 in a volume (the angle in space).
  EXPECT_NEAR(profile[0].difference, D == 2 ? -pi / 2 : pi / 2, 1e-12);
  const auto across = evaluate_drift(profile);
  EXPECT_DOUBLE_EQ(across.harvesting_fraction, 0.0);  // |difference| = pi/2 is not < pi/2
  EXPECT_NEAR(across.cost_u, 5.0, 1e-12);             // Fc = K/2 = 1/2 per metre
  const auto against_profile = profile_in(at<D>(-3.0, 0.0));
  EXPECT_NEAR(against_profile[0].difference, pi, 1e-12);  // 0 - pi, wrapped into (-pi, pi]
  const auto against = evaluate_drift(against_profile);
  EXPECT_NEAR(against.cost_u, 10.0, 1e-12);
  EXPECT_NEAR(against.mean_abs_difference, pi, 1e-12);
}

TEST(DriftMetrics, InAVolumeThetaIsTheAngleInSpace) {
  // An eastward track under a current rising at 60 degrees: Theta = pi/3 although the
  // horizontal headings agree; a vertical current is across the track (pi/2), and a climb
  // against a downdraft is against it (pi).
  const double pi = std::numbers::pi;
  const auto rising = profile_in(Vec3{1.0, 0.0, std::sqrt(3.0)});
  EXPECT_NEAR(rising[0].difference, pi / 3, 1e-12);
  EXPECT_NEAR(rising[0].heading, 0.0, 1e-12);
  EXPECT_NEAR(rising[0].drift_angle, 0.0, 1e-12);  // the horizontal part points east
  EXPECT_NEAR(evaluate_drift(rising).cost_u, 10.0 * 0.5 * (1.0 - 0.5), 1e-12);
  const auto up = profile_in(Vec3{0.0, 0.0, 2.0});
  EXPECT_NEAR(up[0].difference, pi / 2, 1e-12);
  const std::vector<Vec3> climb = {{10.0, 10.0, 2.0}, {10.0, 10.0, 12.0}};
  const auto down = drift_profile(uniform_drift(cube<3>(20), Vec3{0.0, 0.0, -1.0}), climb);
  ASSERT_EQ(down.size(), 1u);
  EXPECT_NEAR(down[0].difference, pi, 1e-12);
  EXPECT_EQ(down[0].direction, (Vec3{0.0, 0.0, 1.0}));
}

TYPED_TEST(DriftMetricsDims, ZeroDriftHasNoAngle) {
  constexpr int D = TypeParam::value;
  const auto profile = profile_in(Vec<D>{});
  EXPECT_TRUE(std::isnan(profile[0].difference));
  const auto m = evaluate_drift(profile);
  EXPECT_DOUBLE_EQ(m.harvesting_fraction, 0.0);
  EXPECT_NEAR(m.cost_u, 5.0, 1e-12);  // cos Theta := 0 where |Psi| = 0
  EXPECT_TRUE(std::isnan(m.mean_abs_difference));
}

TYPED_TEST(DriftMetricsDims, GroundSpeedHandValues) {
  constexpr int D = TypeParam::value;
  auto h = [](double x, double y) { return at<D>(x, y); };
  EXPECT_DOUBLE_EQ(ground_speed(h(1, 0), h(1, 0), 2.0), 3.0);             // tail current
  EXPECT_DOUBLE_EQ(ground_speed(h(-1, 0), h(1, 0), 2.0), 1.0);            // head current
  EXPECT_DOUBLE_EQ(ground_speed(h(0, 1), h(1, 0), 2.0), std::sqrt(3.0));  // cross: crab angle
  EXPECT_TRUE(std::isnan(ground_speed(h(0, 1), h(3, 0), 2.0)));           // cannot hold the track
  EXPECT_TRUE(std::isnan(ground_speed(h(-1, 0), h(2, 0), 2.0)));          // stands still
  if constexpr (D == 3) {
    EXPECT_DOUBLE_EQ(ground_speed(Vec3{0, 0, 1}, Vec3{1, 0, 0}, 2.0), std::sqrt(3.0));  // climb
    EXPECT_DOUBLE_EQ(ground_speed(Vec3{0, 0, 1}, Vec3{0, 0, -1}, 2.0), 1.0);  // into a downdraft
  }
}

TYPED_TEST(DriftMetricsDims, TraverseTimeAndEnergy) {
  constexpr int D = TypeParam::value;
  const VehicleModel vehicle{2.0, 0.5};
  const auto with = traverse(profile_in(at<D>(1.0, 0.0)), vehicle);
  EXPECT_TRUE(with.feasible);
  EXPECT_NEAR(with.time_s, 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(with.still_time_s, 5.0, 1e-12);
  EXPECT_NEAR(with.energy_j, 0.5 * 8.0 * 10.0 / 3.0, 1e-12);
  const auto blocked = traverse(profile_in(at<D>(-2.5, 0.0)), vehicle);
  EXPECT_FALSE(blocked.feasible);
  EXPECT_TRUE(std::isinf(blocked.time_s));
  EXPECT_NEAR(blocked.infeasible_length, 10.0, 1e-12);
  if constexpr (D == 3) {
    // A vertical current of 1 m/s across the eastward track: crabbing, sqrt(2^2 - 1) m/s.
    const auto across = traverse(profile_in(Vec3{0.0, 0.0, 1.0}), vehicle);
    EXPECT_NEAR(across.time_s, 10.0 / std::sqrt(3.0), 1e-12);
  }
}

}  // namespace
}  // namespace ghpf
