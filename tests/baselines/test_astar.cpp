// SPDX-License-Identifier: Apache-2.0
// A* against hand-computed paths, an independent Bellman-Ford, and the common evaluator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "brute_force.hpp"
#include "core/problems.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"

namespace ghpf::baselines {
namespace {

TEST(AStar, OpenGridCostIsTheOctileDistance) {
  const FitnessMap p = testing::uniform_map(20, 12, 1.0, 0.5);
  const GridPath path = astar(p, {1, 2}, {17, 9});
  EXPECT_NEAR(path.cost, 0.5 * (9.0 + 7.0 * std::numbers::sqrt2), 1e-12);
  EXPECT_EQ(path.cells.front(), (CellIndex{1, 2}));
  EXPECT_EQ(path.cells.back(), (CellIndex{17, 9}));
}

TEST(AStar, NeverCutsACorner) {
  FitnessMap p = testing::uniform_map(3, 3);
  p(1, 0) = 0.0;  // one side of the diagonal (0,0)-(1,1) blocked: two straight moves instead
  const GridPath around = astar(p, {0, 0}, {1, 1});
  EXPECT_DOUBLE_EQ(around.cost, 2.0);
  ASSERT_EQ(around.cells.size(), 3u);
  EXPECT_EQ(around.cells[1], (CellIndex{0, 1}));
  p(0, 1) = 0.0;  // both sides blocked: the diagonal is a wall
  try {
    astar(p, {0, 0}, {1, 1});
    FAIL() << "expected no path";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNoPath);
  }
}

TEST(AStar, PaysTheMeanOfOneOverPerEdge) {
  FitnessMap p = testing::uniform_map(3, 1);
  p(1, 0) = 0.25;
  // (0) -> (1): 1 x (1 + 4)/2, (1) -> (2): 1 x (4 + 1)/2.
  EXPECT_DOUBLE_EQ(astar(p, {0, 0}, {2, 0}).cost, 5.0);
}

TEST(AStar, DetoursAroundLowFitnessWhenCheaper) {
  FitnessMap p = testing::uniform_map(5, 3);
  p(2, 1) = 0.01;  // straight through costs ~100; around costs 2 + 2 sqrt(2)
  const GridPath path = astar(p, {0, 1}, {4, 1});
  EXPECT_NEAR(path.cost, 2.0 + 2.0 * std::numbers::sqrt2, 1e-12);
  for (const CellIndex c : path.cells) EXPECT_FALSE(c == (CellIndex{2, 1}));
}

TEST(AStar, MatchesBruteForceOnRandomMaps) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    FitnessMap p = testing::obstacle_map(23, 17, seed, 0.25);
    const CellIndex goal{20, 14};
    p[goal] = 0.9;
    const std::vector<double> reference = testing::brute_force_costs(p, goal);
    const GridGeometry& g = p.geometry();
    int compared = 0;
    for (int j = 0; j < g.ny; j += 3) {
      for (int i = 0; i < g.nx; i += 2) {
        const CellIndex s{i, j};
        if (!(p[s] > 0.0) || s == goal) continue;
        const double want = reference[g.index(s)];
        if (!std::isfinite(want)) {
          try {
            astar(p, s, goal);
            ADD_FAILURE() << "A* found a path the brute force did not";
          } catch (const Error& e) {
            EXPECT_EQ(e.code(), ErrorCode::kNoPath);
          }
          continue;
        }
        EXPECT_NEAR(astar(p, s, goal).cost, want, 1e-9 * want) << "seed " << seed;
        ++compared;
      }
    }
    EXPECT_GT(compared, 20);
  }
}

// Each edge joins two centres, half in each cell (a diagonal meets the side cells only in the
// shared corner), so the evaluator's exact risk integral equals the A* cost.
TEST(AStar, EvaluatorRiskEqualsTheSearchCost) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    FitnessMap p = testing::obstacle_map(30, 20, seed, 0.2, 0.0, true);
    const CellIndex start{1, 1};
    const CellIndex goal{28, 18};
    p[start] = p[goal] = 1.0;
    const GridPath path = astar(p, start, goal);  // 20 % obstacles: these seeds connect
    const std::vector<Vec2> poly = world_path(
        p.geometry(), path.cells, p.geometry().cell_center(start), p.geometry().cell_center(goal));
    const PathMetrics m = evaluate_path(p, poly);
    EXPECT_NEAR(m.risk, path.cost, 1e-9 * path.cost);
    EXPECT_NEAR(path_cost(p, path.cells), path.cost, 1e-9 * path.cost);
    EXPECT_GT(m.min_fitness, 0.0);
  }
}

}  // namespace
}  // namespace ghpf::baselines
