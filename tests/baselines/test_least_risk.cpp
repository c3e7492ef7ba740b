// SPDX-License-Identifier: Apache-2.0
// The 16-connected least-risk reference against straight lines, an independent Bellman-Ford
// whose edges are scored by evaluate_path itself, and A* (its 8-connected subgraph).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/problems.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/least_risk.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"

namespace ghpf::baselines {
namespace {

// Bellman-Ford over the 16 moves with each edge scored by evaluate_path on the two-point
// polyline between the centres: shares no code with least_risk() but the evaluator.
std::vector<double> brute_force_16(const FitnessMap& p, CellIndex goal) {
  const GridGeometry& g = p.geometry();
  const auto open = [&](int i, int j) { return g.contains({i, j}) && p(i, j) > 0.0; };
  const int offsets[16][2] = {{1, 0},   {0, 1},   {-1, 0}, {0, -1}, {1, 1},  {-1, 1},
                              {-1, -1}, {1, -1},  {2, 1},  {1, 2},  {-1, 2}, {-2, 1},
                              {-2, -1}, {-1, -2}, {1, -2}, {2, -1}};
  std::vector<double> d(g.cell_count(), std::numeric_limits<double>::infinity());
  d[g.index(goal)] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        if (!open(i, j)) continue;
        for (const auto& o : offsets) {
          const int di = o[0];
          const int dj = o[1];
          if (!open(i + di, j + dj)) continue;
          if (std::abs(di) == 1 && std::abs(dj) == 1 && !(open(i + di, j) && open(i, j + dj)))
            continue;
          const std::vector<Vec2> seg{g.cell_center({i, j}), g.cell_center({i + di, j + dj})};
          const double e = evaluate_path(p, seg).risk;
          if (!std::isfinite(e)) continue;
          const double via = d[g.index(i + di, j + dj)] + e;
          if (via < d[g.index(i, j)] * (1.0 - 1e-14)) {
            d[g.index(i, j)] = via;
            changed = true;
          }
        }
      }
    }
  }
  return d;
}

FitnessMap two_valued_map(int nx, int ny, std::uint32_t seed, double low, double blocked_fraction) {
  FitnessMap p = testing::uniform_map(nx, ny, 1.0, 0.25);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    const double r = u(rng);
    v = r < blocked_fraction ? 0.0 : (r < 0.5 ? low : 1.0);
  }
  return p;
}

TEST(LeastRisk, UniformMapStraightLinesAlongTheMovesCostTheirLength) {
  const FitnessMap p = testing::uniform_map(20, 12, 1.0, 0.5);
  EXPECT_NEAR(least_risk(p, {1, 2}, {9, 6}).cost, 0.5 * std::hypot(8.0, 4.0), 1e-12);
  EXPECT_NEAR(least_risk(p, {1, 1}, {8, 1}).cost, 0.5 * 7.0, 1e-12);
  EXPECT_NEAR(least_risk(p, {2, 1}, {6, 9}).cost, 0.5 * std::hypot(4.0, 8.0), 1e-12);
  // Off the 16 directions the graph path is above the straight line, but by less than the
  // 8-connected octile path (at most 1 / cos(atan(1/2) / 2) - 1 = 2.7 % above it).
  const double direct = 0.5 * std::hypot(15.0, 2.0);
  const double cost = least_risk(p, {2, 3}, {17, 5}).cost;
  EXPECT_GE(cost, direct - 1e-12);
  EXPECT_LT(cost, 1.027 * direct);
  EXPECT_LT(cost, astar(p, {2, 3}, {17, 5}).cost);
}

TEST(LeastRisk, MatchesBruteForceScoredByTheEvaluatorOnTwoValuedMaps) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const FitnessMap p = two_valued_map(14, 11, seed, seed % 2 ? 0.1 : 0.4, 0.15);
    const CellIndex goal{12, 9};
    const CellIndex start{1, 1};
    if (!(p[goal] > 0.0) || !(p[start] > 0.0)) continue;
    const std::vector<double> d = brute_force_16(p, goal);
    const double expected = d[p.geometry().index(start)];
    if (!std::isfinite(expected)) continue;
    const GridPath path = least_risk(p, start, goal);
    EXPECT_NEAR(path.cost, expected, 1e-9 * expected) << "seed " << seed;
    // The evaluator scores the cell-centre polyline at the same cost and it never meets P = 0.
    const PathMetrics m =
        evaluate_path(p, world_path(p.geometry(), path.cells, p.geometry().cell_center(start),
                                    p.geometry().cell_center(goal)));
    EXPECT_NEAR(m.risk, path.cost, 1e-9 * path.cost) << "seed " << seed;
    EXPECT_GT(m.min_fitness, 0.0) << "seed " << seed;
    // Never worse than A* on its 8-connected subgraph.
    EXPECT_LE(path.cost, astar(p, start, goal).cost * (1.0 + 1e-12)) << "seed " << seed;
  }
}

TEST(LeastRisk, NeverEntersForbiddenCellsOnObstacleMaps) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    FitnessMap p = testing::obstacle_map(40, 30, seed, 0.25);
    p(1, 1) = 1.0;
    p(38, 28) = 1.0;
    GridPath path;
    try {
      path = least_risk(p, {1, 1}, {38, 28});
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath);
      continue;
    }
    const PathMetrics m =
        evaluate_path(p, world_path(p.geometry(), path.cells, p.geometry().cell_center({1, 1}),
                                    p.geometry().cell_center({38, 28})));
    EXPECT_TRUE(std::isfinite(m.risk)) << "seed " << seed;
    EXPECT_GT(m.min_fitness, 0.0) << "seed " << seed;
  }
}

TEST(LeastRisk, KnightMovesCrossFourCellsAndNoCornerIsCut) {
  FitnessMap p = testing::uniform_map(3, 2);
  // (0,0) -> (2,1) crosses (0,0), (1,0), (1,1), (2,1): a wall in any of them blocks it.
  p(1, 0) = 0.0;
  EXPECT_EQ(long_move_cost(p, {0, 0}, long_moves()[8]), std::numeric_limits<double>::infinity());
  p(1, 0) = 0.5;
  EXPECT_NEAR(long_move_cost(p, {0, 0}, long_moves()[8]),
              evaluate_path(p, std::vector<Vec2>{{0.5, 0.5}, {2.5, 1.5}}).risk, 1e-14);
  p(1, 0) = 0.0;
  p(0, 1) = 0.0;
  try {
    least_risk(p, {0, 0}, {1, 1});
    FAIL() << "expected no path through the corner";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNoPath);
  }
}

}  // namespace
}  // namespace ghpf::baselines
