// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

TEST(Planner, PlansInWorldCoordinates) {
  FitnessMap p = testing::white_noise_map(40, 30, 5);
  p.geometry().resolution = 0.1;
  p.geometry().origin = {-2.0, 1.0};
  const Vec2 s{-1.85, 1.25}, t{1.6, 3.7};
  const PlanResult r = plan(p, s, t);
  EXPECT_TRUE(r.path.reached_goal());
  EXPECT_EQ(r.path.points.front(), s);
  EXPECT_EQ(r.path.points.back(), t);
  EXPECT_GT(r.metrics.length, norm(t - s) - 1e-9);
  EXPECT_GE(r.metrics.risk, r.metrics.length);  // 1/P >= 1
  EXPECT_GT(r.metrics.min_fitness, 0.0);
  EXPECT_EQ(r.potential.start, (CellIndex{1, 2}));
  EXPECT_GE(r.times.total, r.times.solve);
}

TEST(Planner, OutsideTheMapNamesThePoint) {
  const FitnessMap p = testing::uniform_map(10, 10);
  try {
    plan(p, {11.0, 5.0}, {2.0, 2.0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
    EXPECT_NE(std::string(e.what()).find("start (11, 5)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ghpf
