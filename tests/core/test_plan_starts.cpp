// SPDX-License-Identifier: Apache-2.0
// Many starts from one solve: from every admissible cell of small maps, in every start-free
// setting, the path reaches the goal and never touches a P = 0 cell.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"
#include "setting_maps.hpp"

namespace ghpf {
namespace {

// Every point of the path, and 16 points along each segment, lie in cells with P > 0.
bool avoids_forbidden(const FitnessMap& p, const std::vector<Vec2>& path) {
  const GridGeometry& g = p.geometry();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (int s = 0; s <= 16; ++s) {
      const Vec2 q = path[k] + (s / 16.0) * (path[k + 1] - path[k]);
      const std::optional<CellIndex> c = g.cell_at(q);
      if (!c || !(p[*c] > 0.0)) return false;
    }
  }
  return true;
}

class EveryStart : public ::testing::TestWithParam<HpfSetting> {};

TEST_P(EveryStart, ReachesTheGoalAndAvoidsForbiddenCells) {
  for (std::uint32_t seed = 0; seed <= 2; ++seed) {
    const FitnessMap p = testing::fig7_map(26, 18, seed);
    const GridGeometry& g = p.geometry();
    const Vec2 goal = g.cell_center(testing::fig7_goal(p));
    PlanOptions o;
    o.potential.setting = GetParam();
    // The solve alone first, for the cells it found admissible.
    const MultiPlanResult field = plan_starts(p, {}, goal, o);
    EXPECT_TRUE(field.paths.empty());
    std::vector<Vec2> starts;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (is_admissible(field.potential.state(i, j))) starts.push_back(g.cell_center({i, j}));
    // Off-centre points too, near cell corners.
    const std::size_t centres = starts.size();
    for (std::size_t k = 0; k < centres; k += 7) starts.push_back(starts[k] + Vec2{0.37, -0.41});
    const MultiPlanResult r = plan_starts(p, starts, goal, o);
    ASSERT_EQ(r.paths.size(), starts.size());
    ASSERT_EQ(r.metrics.size(), starts.size());
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const TracedPath& path = r.paths[k];
      EXPECT_TRUE(path.reached_goal()) << k;
      EXPECT_EQ(path.points.front(), starts[k]);
      EXPECT_EQ(path.points.back(), goal);
      EXPECT_TRUE(avoids_forbidden(p, path.points)) << "seed " << seed << " start " << k;
      EXPECT_TRUE(std::isfinite(r.metrics[k].risk)) << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Settings, EveryStart,
                         ::testing::Values(HpfSetting::kNeumannInflow, HpfSetting::kDirichlet,
                                           HpfSetting::kBiharmonic),
                         [](const ::testing::TestParamInfo<HpfSetting>& info) {
                           std::string name(hpf_setting_name(info.param));
                           for (char& ch : name) ch = ch == '-' ? '_' : ch;  // gtest: [A-Za-z0-9_]
                           return name;
                         });

TEST(PlanStarts, OneSolveServesEveryStart) {
  // The same field whatever the starts: one solve, and paths that match single plans.
  const FitnessMap p = testing::fig7_map(24, 16, 1);
  PlanOptions o;
  o.potential.setting = HpfSetting::kDirichlet;
  const Vec2 goal = p.geometry().cell_center(testing::fig7_goal(p));
  const std::vector<Vec2> starts = {{1.5, 1.5}, {2.5, 14.5}, {12.2, 8.7}};
  const MultiPlanResult many = plan_starts(p, starts, goal, o);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const PlanResult one = plan(p, starts[k], goal, o);
    EXPECT_EQ(one.potential.v.storage(), many.potential.v.storage());
    EXPECT_EQ(one.path.points, many.paths[k].points) << k;
    EXPECT_EQ(one.metrics.length, many.metrics[k].length);
  }
}

ErrorCode error_of(const FitnessMap& p, std::vector<Vec2> starts, Vec2 goal, HpfSetting s,
                   std::string* message = nullptr) {
  PlanOptions o;
  o.potential.setting = s;
  try {
    plan_starts(p, starts, goal, o);
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  return ErrorCode::kInternal;
}

TEST(PlanStarts, BadStartsNamedByTheirNumber) {
  FitnessMap p = testing::fig7_map(24, 16);
  const Vec2 goal = p.geometry().cell_center(testing::fig7_goal(p));
  // A pocket with P > 0 walled off from the goal.
  p(0, 1) = p(1, 1) = p(1, 0) = 0.0;
  std::string msg;
  EXPECT_EQ(error_of(p, {{2.5, 2.5}, {30.0, 2.0}}, goal, HpfSetting::kDirichlet, &msg),
            ErrorCode::kInvalidProblem);
  EXPECT_NE(msg.find("start 2"), std::string::npos) << msg;
  EXPECT_EQ(error_of(p, {{2.5, 2.5}, {1.5, 1.5}}, goal, HpfSetting::kDirichlet, &msg),
            ErrorCode::kInvalidProblem);  // (1, 1) is P = 0
  EXPECT_NE(msg.find("forbidden"), std::string::npos) << msg;
  EXPECT_EQ(error_of(p, {{0.5, 0.5}}, goal, HpfSetting::kNeumannInflow, &msg), ErrorCode::kNoPath);
  EXPECT_NE(msg.find("start (0.5, 0.5)"), std::string::npos) << msg;
  EXPECT_EQ(error_of(p, {{2.5, 2.5}}, goal, HpfSetting::kNeumann), ErrorCode::kUsage);
}

}  // namespace
}  // namespace ghpf
