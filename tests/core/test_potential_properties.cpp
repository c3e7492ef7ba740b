// SPDX-License-Identifier: Apache-2.0
// What the paper proves, checked on the discrete field: Prop. 1 (no current into P = 0),
// Prop. 2 (no interior extrema, on random maps), the Dirichlet principle of eq. (35).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/potential.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

ErrorCode error_of(const FitnessMap& p, CellIndex s, CellIndex g, PotentialOptions o = {}) {
  try {
    solve_potential(p, s, g, o);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

TEST(Properties, NoInteriorExtremumOnRandomMaps) {
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    FitnessMap p = testing::obstacle_map(37, 29, seed, 0.05 * (seed % 6), 0.0, seed % 2 == 0);
    p(0, 0) = 1.0;
    p(36, 28) = 1.0;
    try {
      const Potential pot = solve_potential(p, {0, 0}, {36, 28});
      EXPECT_LE(testing::max_principle_violation(pot), 1e-9) << seed;
      // Extremes only on the boundary data: pockets reached only through the start (or goal)
      // cell sit exactly at 1 (or 0), a plateau, never beyond.
      for (int j = 0; j < 29; ++j) {
        for (int i = 0; i < 37; ++i) {
          if (pot.state(i, j) != CellState::kActive) continue;
          EXPECT_GE(pot.v(i, j), -1e-9);
          EXPECT_LE(pot.v(i, j), 1.0 + 1e-9);
        }
      }
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath) << seed;  // dense obstacles may seal the goal off
    }
  }
}

TEST(Properties, NoCurrentCrossesIntoForbiddenCells) {
  FitnessMap p = testing::obstacle_map(30, 30, 9, 0.2);
  p(0, 0) = p(29, 29) = 1.0;
  const Potential pot = solve_potential(p, {0, 0}, {29, 29});
  const GridGeometry& g = p.geometry();
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (p(i, j) != 0.0) continue;
      const std::size_t c = g.index(i, j);
      EXPECT_EQ(pot.faces.east[c], 0.0);
      EXPECT_EQ(pot.faces.north[c], 0.0);
      if (i > 0) {
        EXPECT_EQ(pot.faces.east[c - 1], 0.0);
      }
      if (j > 0) {
        EXPECT_EQ(pot.faces.north[g.index(i, j - 1)], 0.0);
      }
      EXPECT_EQ(pot.state(i, j), CellState::kForbidden);
    }
  }
}

TEST(Properties, SolutionMinimisesDirichletEnergy) {
  FitnessMap p = testing::white_noise_map(25, 25, 3);
  const Potential pot = solve_potential(p, {2, 2}, {22, 20});
  const double e0 = dirichlet_energy(pot.faces, pot.state, pot.v);
  EXPECT_GT(e0, 0.0);
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const double scale : {1e-1, 1e-3, 1e-5}) {
    Field<double> w = pot.v;
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (pot.state.storage()[k] == CellState::kActive) w.storage()[k] += scale * n(rng);
    }
    // E(V + d) - E(V) = d^T A d > 0 when V solves eq. (10): the first-order term vanishes.
    EXPECT_GT(dirichlet_energy(pot.faces, pot.state, w), e0) << scale;
  }
  // Energy equals the current from the source (V(start) - V(goal) = 1): I = sum g (1 - V_n).
  double current = 0.0;
  const CellIndex s{2, 2};
  const int di[4] = {1, -1, 0, 0};
  const int dj[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    current += testing::hm(p(s.i, s.j), p(s.i + di[k], s.j + dj[k])) *
               (1.0 - pot.v(s.i + di[k], s.j + dj[k]));
  }
  EXPECT_NEAR(e0, current, 1e-8 * current);
}

TEST(Properties, BadProblemsAreTypedErrors) {
  FitnessMap p = testing::uniform_map(10, 10);
  p(5, 5) = 0.0;
  EXPECT_EQ(error_of(p, {1, 1}, {1, 1}), ErrorCode::kInvalidProblem);   // start == goal
  EXPECT_EQ(error_of(p, {5, 5}, {1, 1}), ErrorCode::kInvalidProblem);   // start forbidden
  EXPECT_EQ(error_of(p, {1, 1}, {5, 5}), ErrorCode::kInvalidProblem);   // goal forbidden
  EXPECT_EQ(error_of(p, {-1, 1}, {5, 1}), ErrorCode::kInvalidProblem);  // outside
  EXPECT_EQ(error_of(p, {1, 1}, {5, 10}), ErrorCode::kInvalidProblem);
  for (int j = 0; j < 10; ++j) p(7, j) = 0.0;
  EXPECT_EQ(error_of(p, {1, 1}, {9, 9}), ErrorCode::kNoPath);
  p(3, 3) = std::nan("");
  EXPECT_EQ(error_of(p, {1, 1}, {2, 2}), ErrorCode::kInvalidMap);
}

TEST(Properties, FloorKeepsAFieldInsideForbiddenRegions) {
  FitnessMap p = testing::uniform_map(20, 20);
  for (int j = 5; j < 15; ++j) {
    for (int i = 5; i < 15; ++i) p(i, j) = 0.0;
  }
  PotentialOptions o;
  o.floor = 1e-3;
  // Without the floor the start would be forbidden; with it, the block conducts weakly (Fig. 9).
  EXPECT_EQ(error_of(p, {10, 10}, {1, 1}), ErrorCode::kInvalidProblem);
  const Potential pot = solve_potential(p, {10, 10}, {1, 1}, o);
  EXPECT_EQ(pot.forbidden_cells, 0u);
  EXPECT_EQ(pot.state(8, 8), CellState::kActive);
  EXPECT_LT(pot.v(8, 8), 1.0);
  EXPECT_GT(pot.v(8, 8), pot.v(3, 3));
  EXPECT_EQ(error_of(p, {10, 10}, {1, 1}, PotentialOptions{.floor = 1.5}), ErrorCode::kUsage);
}

}  // namespace
}  // namespace ghpf
