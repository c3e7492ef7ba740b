// SPDX-License-Identifier: Apache-2.0
// detail::trace_leg, the piece of the tracer each rank runs on its band (docs/distributed.md,
// "The path"): it stops where the point leaves the rows given, continues from the state handed
// on as one trace would, and its band-local descent reaches the goal where the streamline
// stalls. No MPI: the rows stand for bands.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"

namespace ghpf {
namespace {

// A 12 x 12 map, all admissible, V = eps * (L1 distance to the goal) with V(start) = 1: with eps
// far below the tracer's flat threshold the streamline stalls at once and only the descent moves.
Potential flat_potential(double eps, const Index<2>& start, const Index<2>& goal) {
  Geometry<2> g;
  g.nx = 12;
  g.ny = 12;
  g.resolution = 0.5;
  g.origin = {10.0, -3.0};
  Potential p;
  p.v = Field<double, 2>(g, 0.0);
  p.state = Field<CellState, 2>(g, CellState::kActive);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      p.v[Index<2>{i, j}] = eps * (std::abs(i - goal[0]) + std::abs(j - goal[1]));
    }
  }
  p.start = start;
  p.goal = goal;
  p.v[start] = 1.0;
  p.state[start] = CellState::kSource;
  p.state[goal] = CellState::kSink;
  p.unknowns = g.cell_count() - 2;
  return p;
}

TEST(TraceLeg, BandDescentReachesTheGoalWhereTheStreamlineStalls) {
  const Potential p = flat_potential(1e-16, {2, 1}, {9, 10});
  const Policy<2> policy(p);
  const Geometry<2>& g = p.v.geometry();
  const Vec2 goal = g.cell_center(p.goal);
  detail::TraceLeg<2> leg;
  leg.pos = g.world_to_grid(g.cell_center(p.start));
  std::vector<Vec2> points;
  const detail::LegEnd end =
      detail::trace_leg<2>(p, policy, {}, 0, g.ny, 100000, goal, leg, points);
  EXPECT_EQ(end, detail::LegEnd::kReachedGoal);
  EXPECT_GT(leg.fallback_steps, 0);
  ASSERT_GE(points.size(), 2U);
  EXPECT_EQ(points.back(), goal);
}

class TraceLegBands : public testing::TestWithParam<double> {};

// By the streamline (eps 1e-3) and by the descent (1e-16), which crosses the rows too.
TEST_P(TraceLegBands, StopsAtTheRowsAndGoesOnFromTheHandedState) {
  const Potential p = flat_potential(GetParam(), {2, 1}, {9, 10});
  const Policy<2> policy(p);
  const Geometry<2>& g = p.v.geometry();
  const Vec2 goal = g.cell_center(p.goal);
  detail::TraceLeg<2> one;
  one.pos = g.world_to_grid(g.cell_center(p.start));
  std::vector<Vec2> whole;
  ASSERT_EQ(detail::trace_leg<2>(p, policy, {}, 0, g.ny, 100000, goal, one, whole),
            detail::LegEnd::kReachedGoal);
  // The same trace in three bands of rows, [0, 4), [4, 8), [8, 12).
  detail::TraceLeg<2> leg;
  leg.pos = g.world_to_grid(g.cell_center(p.start));
  std::vector<Vec2> pieces;
  int legs = 0;
  for (;;) {
    const int band = static_cast<int>(std::floor(leg.pos[1])) / 4;
    const detail::LegEnd end =
        detail::trace_leg<2>(p, policy, {}, 4 * band, 4 * band + 4, 100000, goal, leg, pieces);
    ++legs;
    if (end != detail::LegEnd::kLeftRows) {
      EXPECT_EQ(end, detail::LegEnd::kReachedGoal);
      break;
    }
    ASSERT_LT(legs, 100);
  }
  EXPECT_GE(legs, 3);
  EXPECT_EQ(pieces, whole);
  EXPECT_EQ(leg.rk4_steps, one.rk4_steps);
  EXPECT_EQ(leg.fallback_steps, one.fallback_steps);
  if (GetParam() < 1e-13) {
    EXPECT_GT(leg.fallback_steps, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(TraceLeg, TraceLegBands, testing::Values(1e-3, 1e-16));

TEST(TraceLeg, ALocalMinimumOfVIsAnInternalError) {
  // V flat at 5e-16 but for the start and the goal: past the start's neighbours the descent
  // finds no lower cell (a solve to the tolerance could leave such a pit; an exact one cannot).
  Potential p = flat_potential(1e-16, {2, 1}, {9, 10});
  for (std::size_t c = 0; c < p.v.size(); ++c) p.v.storage()[c] = 5e-16;
  p.v[p.start] = 1.0;
  p.v[p.goal] = 0.0;
  const Policy<2> policy(p);
  const Geometry<2>& g = p.v.geometry();
  detail::TraceLeg<2> leg;
  leg.pos = g.world_to_grid(g.cell_center(p.start));
  std::vector<Vec2> points;
  try {
    detail::trace_leg<2>(p, policy, {}, 0, g.ny, 100000, g.cell_center(p.goal), leg, points);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInternal);
  }
}

}  // namespace
}  // namespace ghpf
