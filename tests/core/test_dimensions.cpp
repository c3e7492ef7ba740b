// SPDX-License-Identifier: Apache-2.0
// One pipeline, two dimensions: the same test bodies on maps (D = 2) and volumes (D = 3). The
// path guarantees (never into P = 0, Prop. 1; the goal from every admissible cell, Prop. 6),
// every planning option honoured in both dimensions, and an honest status.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/potential/setting_potential.hpp"

#include "dimensions.hpp"
#include "guarantees.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

using testing::BothDimensions;
using testing::corner;
using testing::cube;
using testing::expect_reaches_goal_from_everywhere;
using testing::point;

// A random obstacle grid: P = 0 with probability `fraction`, graded P in [0.2, 1] elsewhere.
template <int D>
Fitness<D> obstacle_grid(int n, std::uint32_t seed, double fraction) {
  return testing::obstacle_grid(cube<D>(n), seed, fraction, 0.0, true, 0.2);
}

template <class T>
class Dimensions : public ::testing::Test {};
TYPED_TEST_SUITE(Dimensions, BothDimensions);

TYPED_TEST(Dimensions, ReachesGoalFromEveryAdmissibleCellOfRandomGrids) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 28 : 10;
  int solved = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    Fitness<D> p = obstacle_grid<D>(n, seed, 0.06 * seed);
    p[corner<D>(1)] = p[corner<D>(n - 2)] = 1.0;
    try {
      const BasicPotential<D> pot = solve_potential(p, corner<D>(1), corner<D>(n - 2));
      EXPECT_GT(expect_reaches_goal_from_everywhere(pot, point<D>(n - 1.5)), 0) << seed;
      ++solved;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath) << seed;  // ends sealed off by the obstacles
    }
  }
  EXPECT_GE(solved, 3);
}

// Settings of Fig. 7 without a start: one solve, every admissible cell reaches the goal.
TYPED_TEST(Dimensions, StartFreeSettingsLeadToTheGoalFromEverywhere) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 24 : 9;
  Fitness<D> p = obstacle_grid<D>(n, 7, 0.15);
  p[corner<D>(n / 2)] = 1.0;
  for (const HpfSetting setting : {HpfSetting::kDirichlet, HpfSetting::kNeumannInflow}) {
    PotentialOptions options;
    options.setting = setting;
    const BasicPotential<D> pot = solve_goal_potential(p, corner<D>(n / 2), options);
    EXPECT_EQ(pot.setting, setting);
    EXPECT_EQ(pot.start, corner<D>(-1));
    // The discrete maximum principle: every active cell has a lower admissible neighbour.
    const Geometry<D>& g = p.geometry();
    for (std::size_t c = 0; c < p.size(); ++c) {
      if (pot.state.storage()[c] != CellState::kActive) continue;
      const Index<D> cell = g.cell_of_index(c);
      bool lower = false;
      for (int axis = 0; axis < D; ++axis) {
        for (const int step : {1, -1}) {
          Index<D> m = cell;
          m[axis] += step;
          lower = lower ||
                  (g.contains(m) && is_admissible(pot.state[m]) && pot.v[m] < pot.v.storage()[c]);
        }
      }
      EXPECT_TRUE(lower) << hpf_setting_name(setting) << " " << index_text(cell);
    }
    EXPECT_GT(expect_reaches_goal_from_everywhere(pot, point<D>(n / 2 + 0.5)), 0);
  }
}

// gamma, the setting and the look-ahead reach the solve and the trace in both dimensions: a
// volume used to return the defaults' result for all three.
TYPED_TEST(Dimensions, PlanHonoursEveryOption) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 20 : 8;
  const Fitness<D> p = obstacle_grid<D>(n, 3, 0.0);  // graded, no walls
  const Vec<D> s = point<D>(1.5);
  const Vec<D> t = point<D>(n - 1.5);
  const BasicPlanResult<D> base = plan(p, s, t);
  EXPECT_EQ(base.status, PlanStatus::kReached);

  PlanOptions sharp;
  sharp.potential.gamma = 4.0;
  const BasicPlanResult<D> g4 = plan(p, s, t, sharp);
  EXPECT_NE(g4.potential.v.storage(), base.potential.v.storage());
  // gamma 4 is the field of P^4 (the conductivity the solve uses), to the solver's tolerance.
  const BasicPotential<D> p4 =
      solve_potential(conductivity(p, 4.0, 0.0), g4.potential.start, g4.potential.goal);
  for (std::size_t c = 0; c < p.size(); ++c) {
    EXPECT_NEAR(g4.potential.v.storage()[c], p4.v.storage()[c], 1e-8);
  }

  PlanOptions dirichlet;
  dirichlet.potential.setting = HpfSetting::kDirichlet;
  const BasicPlanResult<D> d = plan(p, s, t, dirichlet);
  EXPECT_EQ(d.potential.setting, HpfSetting::kDirichlet);
  EXPECT_EQ(d.potential.start, corner<D>(-1));  // no source in a start-free setting
  EXPECT_TRUE(d.path.reached_goal());

  PlanOptions short_look;
  short_look.trace.max_length_cells = 2.0;
  const BasicPlanResult<D> look = plan(p, s, t, short_look);
  EXPECT_EQ(look.status, PlanStatus::kStoppedShort);
  EXPECT_FALSE(look.path.reached_goal());
  EXPECT_LT(look.metrics.length, 3.0);
  EXPECT_NE(look.path.points.back(), t);
}

// A reached status is earned: the same path with a look-ahead longer than it still ends at the
// goal, and one shorter does not.
TYPED_TEST(Dimensions, StatusFollowsTheTrace) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 16 : 7;
  const Fitness<D> p(cube<D>(n), 1.0);
  const BasicPotential<D> pot = solve_potential(p, corner<D>(1), corner<D>(n - 2));
  const Policy<D> policy(pot);
  TraceOptions o;
  const BasicTracedPath<D> full = trace_path(pot, policy, point<D>(1.5), point<D>(n - 1.5), o);
  ASSERT_TRUE(full.reached_goal());
  const double length = evaluate_path(p, full.points).length;
  o.max_length_cells = length + 5.0;
  EXPECT_TRUE(trace_path(pot, policy, point<D>(1.5), point<D>(n - 1.5), o).reached_goal());
  o.max_length_cells = 0.5 * length;
  EXPECT_EQ(trace_path(pot, policy, point<D>(1.5), point<D>(n - 1.5), o).status,
            TraceStatus::kLookAhead);
}

// What stays refused is refused by the library, in both dimensions, with kUsage.
TYPED_TEST(Dimensions, LibraryRefusesWhatItCannotDo) {
  constexpr int D = TypeParam::value;
  const Fitness<D> p(cube<D>(6), 1.0);
  auto code_of = [&](const PlanOptions& o) -> std::optional<ErrorCode> {
    try {
      (void)plan(p, point<D>(0.5), point<D>(5.5), o);
    } catch (const Error& e) {
      return e.code();
    }
    return std::nullopt;
  };
  PlanOptions bad_gamma;
  bad_gamma.potential.gamma = 0.5;
  EXPECT_EQ(code_of(bad_gamma), ErrorCode::kUsage);
  PlanOptions bad_step;
  bad_step.trace.step_cells = 0.0;
  EXPECT_EQ(code_of(bad_step), ErrorCode::kUsage);
  PlanOptions bad_look;
  bad_look.trace.max_length_cells = -1.0;
  EXPECT_EQ(code_of(bad_look), ErrorCode::kUsage);
  PlanOptions biharmonic;
  biharmonic.potential.setting = HpfSetting::kBiharmonic;
  EXPECT_EQ(code_of(biharmonic), D == 2 ? std::nullopt : std::optional(ErrorCode::kUsage));
}

// Many starts from one solve, in both dimensions.
TYPED_TEST(Dimensions, ManyStartsOneSolve) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 18 : 8;
  const Fitness<D> p = obstacle_grid<D>(n, 11, 0.0);
  PlanOptions o;
  o.potential.setting = HpfSetting::kDirichlet;
  const std::vector<Vec<D>> starts = {point<D>(1.5), point<D>(2.5), point<D>(n - 2.5)};
  const BasicMultiPlanResult<D> r = plan_starts(p, starts, point<D>(n / 2 + 0.5), o);
  ASSERT_EQ(r.paths.size(), starts.size());
  for (std::size_t k = 0; k < starts.size(); ++k) {
    EXPECT_TRUE(r.paths[k].reached_goal()) << k;
    EXPECT_EQ(r.paths[k].points.front(), starts[k]);
  }
}

// The warm start is taken in both dimensions: from the converged field the solve needs at most
// one iteration, from zero it needs several.
TYPED_TEST(Dimensions, WarmStartFromTheSolution) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 40 : 12;
  const Fitness<D> p = obstacle_grid<D>(n, 5, 0.1);
  Fitness<D> q = p;
  q[corner<D>(1)] = q[corner<D>(n - 2)] = 1.0;
  BasicPotential<D> cold;
  try {
    cold = solve_potential(q, corner<D>(1), corner<D>(n - 2));
  } catch (const Error& e) {
    GTEST_SKIP() << "seed seals the ends: " << e.what();
  }
  const BasicPotential<D> warm =
      solve_potential(q, corner<D>(1), corner<D>(n - 2), {}, {}, &cold.v);
  EXPECT_GT(cold.report.iterations, 2);
  EXPECT_LE(warm.report.iterations, 1);
}

}  // namespace
}  // namespace ghpf
