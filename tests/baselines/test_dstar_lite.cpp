// SPDX-License-Identifier: Apache-2.0
// D* Lite: after every step of a random sequence of cell changes and robot moves, the repaired
// path costs exactly what a fresh A* finds, and is a valid path of the graph.
#include <gtest/gtest.h>

#include <random>

#include "core/problems.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/dstar_lite.hpp"
#include "ghpf/error.hpp"

namespace ghpf::baselines {
namespace {

void expect_valid(const FitnessMap& p, const GridPath& path, CellIndex start, CellIndex goal) {
  ASSERT_FALSE(path.cells.empty());
  EXPECT_EQ(path.cells.front(), start);
  EXPECT_EQ(path.cells.back(), goal);
  for (std::size_t k = 0; k + 1 < path.cells.size(); ++k) {
    const CellIndex a = path.cells[k];
    const CellIndex b = path.cells[k + 1];
    bool adjacent = false;
    for (const Move& m : moves()) {
      if (a.i + m.di == b.i && a.j + m.dj == b.j) adjacent = move_allowed(p, a, m);
    }
    ASSERT_TRUE(adjacent) << "step " << k << " is not an allowed move";
  }
  EXPECT_NEAR(path_cost(p, path.cells), path.cost, 1e-9 * path.cost);
}

// The cost of a fresh A*, or infinity when there is no path.
double fresh_cost(const FitnessMap& p, CellIndex start, CellIndex goal) {
  try {
    return astar(p, start, goal).cost;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNoPath);
    return std::numeric_limits<double>::infinity();
  }
}

TEST(DStarLite, FirstPlanIsOptimal) {
  FitnessMap p = testing::obstacle_map(40, 30, 7, 0.2);
  const CellIndex s{1, 1}, t{38, 28};
  p[s] = p[t] = 1.0;
  DStarLite d(p, s, t);
  const GridPath path = d.plan();
  EXPECT_NEAR(path.cost, astar(p, s, t).cost, 1e-9 * path.cost);
  expect_valid(p, path, s, t);
}

TEST(DStarLite, EqualsFreshAStarAfterRandomChanges) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    FitnessMap p = testing::obstacle_map(36, 28, seed, 0.15);
    CellIndex s{2, 2};
    const CellIndex t{33, 25};
    p[s] = p[t] = 1.0;
    DStarLite d(p, s, t);
    std::mt19937 rng(seed * 101);
    std::uniform_int_distribution<int> ci(0, 35), cj(0, 27), kind(0, 3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int replans = 0, no_paths = 0;
    for (int round = 0; round < 25; ++round) {
      // A few changes per round: walls appear and vanish, fitness goes up and down.
      std::vector<CellChange> changes;
      for (int n = 0; n < 1 + round % 4; ++n) {
        const CellIndex c{ci(rng), cj(rng)};
        if (c == s || c == t) continue;
        const int k = kind(rng);
        const double value = k == 0 ? 0.0 : k == 1 ? 1.0 : 0.05 + 0.95 * u(rng);
        changes.push_back({c, value});
        p[c] = value;
      }
      d.update_cells(changes);
      const double want = fresh_cost(p, s, t);
      if (!std::isfinite(want)) {
        try {
          d.plan();
          ADD_FAILURE() << "D* Lite found a path where A* did not";
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::kNoPath);
        }
        ++no_paths;
        continue;
      }
      const GridPath path = d.plan();
      ASSERT_NEAR(path.cost, want, 1e-9 * want) << "seed " << seed << " round " << round;
      expect_valid(p, path, s, t);
      ++replans;
      // Every other round the robot moves two cells along its path (the km shift of D* Lite).
      if (round % 2 == 1 && path.cells.size() > 3) {
        s = path.cells[2];
        d.move_start(s);
      }
    }
    EXPECT_GT(replans, 15) << "seed " << seed << " (" << no_paths << " rounds without a path)";
  }
}

TEST(DStarLite, ARepairFarFromThePathExpandsFewCells) {
  const FitnessMap p = testing::uniform_map(80, 80, 1.0);
  const CellIndex s{5, 5}, t{74, 74};
  DStarLite d(p, s, t);
  const GridPath first = d.plan();
  const std::vector<CellChange> far{{{70, 5}, 0.0}, {{71, 5}, 0.0}};
  d.update_cells(far);
  const GridPath second = d.plan();
  EXPECT_DOUBLE_EQ(second.cost, first.cost);
  // A fresh search expands at least the cells of the path; the repair next to nothing.
  EXPECT_LT(second.expanded, first.expanded / 10 + 5);
}

TEST(DStarLite, BlockingThePathReroutesAndUnblockingRestores) {
  FitnessMap p = testing::uniform_map(30, 9, 1.0);
  const CellIndex s{1, 4}, t{28, 4};
  DStarLite d(p, s, t);
  const double open = d.plan().cost;
  std::vector<CellChange> wall, clear;
  for (int j = 0; j < 8; ++j) {
    wall.push_back({{15, j}, 0.0});
    clear.push_back({{15, j}, 1.0});
    p(15, j) = 0.0;
  }
  d.update_cells(wall);
  EXPECT_NEAR(d.plan().cost, astar(p, s, t).cost, 1e-12);
  EXPECT_GT(d.plan().cost, open);
  wall.push_back({{15, 8}, 0.0});  // now sealed
  d.update_cells(wall);
  EXPECT_THROW(d.plan(), Error);
  d.update_cells(clear);
  EXPECT_NEAR(d.plan().cost, open, 1e-12);
}

TEST(DStarLite, RefusesBadChanges) {
  DStarLite d(testing::uniform_map(5, 5), {0, 0}, {4, 4});
  const std::vector<CellChange> outside{{{5, 0}, 0.0}};
  const std::vector<CellChange> bad_value{{{1, 1}, 1.5}};
  try {
    d.update_cells(outside);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
  }
  try {
    d.update_cells(bad_value);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidMap);
  }
}

}  // namespace
}  // namespace ghpf::baselines
