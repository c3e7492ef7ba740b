// SPDX-License-Identifier: Apache-2.0
// Best of the fan (TraceOptions::fan): the least-risk of the streamlines from the start and from
// points a cell around it. It may only lower the risk of eq. (5), keeps every guarantee of the
// field, and with fan 0 is the start's streamline bit for bit; on maps and in volumes.
#include <gtest/gtest.h>

#include "ghpf/error.hpp"
#include "ghpf/plan/drift_planner.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

using testing::BothDimensions;
using testing::corner;
using testing::cube;

template <class T>
class Fan : public ::testing::Test {};
TYPED_TEST_SUITE(Fan, BothDimensions);

TYPED_TEST(Fan, NeverRaisesTheRiskAndKeepsTheGuarantees) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 48 : 14;
  int lower = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    Fitness<D> p = testing::obstacle_grid(cube<D>(n), seed, 0.15, 0.0, true, 0.05);
    const Index<D> s = corner<D>(1), t = corner<D>(n - 2);
    p[s] = p[t] = 1.0;
    const Vec<D> from = p.geometry().cell_center(s), to = p.geometry().cell_center(t);
    PlanOptions plain;
    PlanOptions fan;
    fan.trace.fan = 16;
    try {
      const BasicPlanResult<D> a = plan(p, from, to, plain);
      const BasicPlanResult<D> b = plan(p, from, to, fan);
      EXPECT_LE(b.metrics.risk, a.metrics.risk) << seed;
      lower += b.metrics.risk < a.metrics.risk ? 1 : 0;
      EXPECT_TRUE(b.path.reached_goal()) << seed;
      EXPECT_EQ(b.path.points.front(), from) << seed;
      EXPECT_EQ(b.path.points.back(), to) << seed;
      EXPECT_GT(b.metrics.min_fitness, 0.0) << seed;  // no segment enters P = 0
      // The scores are those of the path kept.
      EXPECT_EQ(b.metrics.risk, evaluate_path(p, b.path.points).risk) << seed;
      // Many starts, one solve: the same choice per start.
      PlanOptions inflow = fan;
      inflow.potential.setting = HpfSetting::kDirichlet;
      const std::vector<Vec<D>> starts{from};
      const BasicMultiPlanResult<D> m = plan_starts<D>(p, starts, to, inflow);
      const BasicPlanResult<D> single = plan(p, from, to, inflow);
      EXPECT_EQ(m.paths.front().points, single.path.points) << seed;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath) << seed;  // a sealed corner: no plan to compare
    }
  }
  EXPECT_GE(lower, 1) << "the fan never found a lower-risk streamline";
}

TYPED_TEST(Fan, ZeroIsTheStartsStreamlineBitForBit) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 40 : 12;
  const Fitness<D> p = testing::obstacle_grid(cube<D>(n), 7, 0.1, 0.0, true, 0.2);
  const Index<D> s = corner<D>(2), t = corner<D>(n - 3);
  Fitness<D> q = p;
  q[s] = q[t] = 1.0;
  const BasicPlanResult<D> r =
      plan(q, q.geometry().cell_center(s), q.geometry().cell_center(t), PlanOptions{});
  const Policy<D> policy(r.potential);
  const BasicTracedPath<D> direct =
      trace_path(r.potential, policy, q.geometry().cell_center(s), q.geometry().cell_center(t));
  EXPECT_EQ(r.path.points, direct.points);
}

TYPED_TEST(Fan, RefusedWhereOneStreamlineIsTheContract) {
  constexpr int D = TypeParam::value;
  const Fitness<D> p(cube<D>(8), 1.0);
  const Vec<D> from = p.geometry().cell_center(corner<D>(1));
  const Vec<D> to = p.geometry().cell_center(corner<D>(6));
  PlanOptions o;
  o.trace.fan = 1025;
  EXPECT_THROW(plan(p, from, to, o), Error);
  o.trace.fan = -1;
  EXPECT_THROW(plan(p, from, to, o), Error);
  o.trace.fan = 4;
  // The session keeps one tracer for the start's streamline; the drift planner compares one
  // streamline with another.
  try {
    BasicPlanner<D> session(p, o);
    ADD_FAILURE() << "a session took a fan";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
  try {
    plan_with_drift(p, from, to, uniform_drift(p.geometry(), Vec<D>{}), DriftOptions{}, o.trace);
    ADD_FAILURE() << "the drift planner took a fan";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}

}  // namespace
}  // namespace ghpf
