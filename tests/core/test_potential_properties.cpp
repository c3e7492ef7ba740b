// SPDX-License-Identifier: Apache-2.0
// What the paper proves, checked on the discrete field: Prop. 1 (no current into P = 0),
// Prop. 2 (no interior extrema, on random maps and volumes, for every solver), the Dirichlet
// principle of eq. (35) (both dimensions, every solver).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/potential.hpp"
#include "problems.hpp"
#include "solvers_under_test.hpp"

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

using testing::Case;
using testing::in_dimension;

/// The problems the solver-parameterised bodies run on, per dimension.
template <int D>
struct FieldProblems;

template <>
struct FieldProblems<2> {
  /// Random maps, obstacle density 0 to 0.25, graded P on even seeds; start and goal at the
  /// corners.
  static std::vector<Case<2>> random() {
    std::vector<Case<2>> out;
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
      FitnessMap p = testing::obstacle_map(37, 29, seed, 0.05 * (seed % 6), 0.0, seed % 2 == 0);
      p(0, 0) = 1.0;
      p(36, 28) = 1.0;
      out.push_back({"map", p, {0, 0}, {36, 28}});
    }
    return out;
  }
  static Case<2> energy() {
    return {"white_noise", testing::white_noise_map(25, 25, 3), {2, 2}, {22, 20}};
  }
};

template <>
struct FieldProblems<3> {
  /// Random volumes, obstacle density 0.1 to 0.4, graded P.
  static std::vector<Case<3>> random() {
    std::vector<Case<3>> out;
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      FitnessVolume p = testing::obstacle_volume(14, 11, 9, seed, 0.1 * seed);
      p(1, 1, 1) = p(12, 9, 7) = 1.0;
      out.push_back({"volume", p, {1, 1, 1}, {12, 9, 7}});
    }
    return out;
  }
  static Case<3> energy() {
    FitnessVolume q = testing::obstacle_volume(10, 9, 8, 7, 0.15);
    q(1, 1, 1) = q(8, 7, 6) = 1.0;
    return {"obstacles", q, {1, 1, 1}, {8, 7, 6}};
  }
};

class EverySolverField : public testing::SolverTest {};

// Prop. 2 on random grids, with the residual recomputed from P and V and the cell roles.
TEST_P(EverySolverField, NoInteriorExtremumOnRandomGrids) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    int seed = 0;
    for (const Case<D>& c : FieldProblems<D>::random()) {
      ++seed;
      try {
        const BasicPotential<D> pot = solve_potential(c.p, c.start, c.goal, options());
        EXPECT_TRUE(pot.report.converged) << seed;
        EXPECT_LT(testing::independent_relative_residual(c.p, pot), 1e-9) << seed;
        EXPECT_LE(testing::max_principle_violation(pot), 1e-9) << seed;
        // Extremes only on the boundary data: pockets reached only through the start (or goal)
        // cell sit exactly at 1 (or 0), a plateau, never beyond.
        for (std::size_t k = 0; k < pot.v.size(); ++k) {
          const double v = pot.v.storage()[k];
          if (pot.state.storage()[k] == CellState::kActive) {
            EXPECT_GE(v, -1e-9);
            EXPECT_LE(v, 1.0 + 1e-9);
          }
          if constexpr (D == 3) {
            // Volumes have always held V in [0, 1] exactly; maps may stray by rounding (above).
            ASSERT_TRUE(v >= 0.0 && v <= 1.0) << v;
          }
          if (!is_admissible(pot.state.storage()[k])) {
            ASSERT_EQ(v, 1.0);
          }
        }
        EXPECT_EQ(pot.unknowns + 2 + pot.excluded_cells + pot.forbidden_cells, c.p.size());
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::kNoPath) << seed;  // dense obstacles may seal the goal off
      }
    }
  });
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

// The Dirichlet principle of eq. (35): V minimises the energy, which equals the current.
TEST_P(EverySolverField, SolutionMinimisesDirichletEnergy) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    const Case<D> c = FieldProblems<D>::energy();
    const BasicPotential<D> pot = solve_potential(c.p, c.start, c.goal, options());
    const double e0 = dirichlet_energy(c.p, pot);
    EXPECT_GT(e0, 0.0);
    if constexpr (D == 2) {
      // A map keeps its faces: the energy from them is the same.
      EXPECT_NEAR(dirichlet_energy(pot.faces, pot.state, pot.v), e0, 1e-12 * e0);
    }
    // E(V + d) - E(V) = d^T A d > 0 when V solves eq. (10): the first-order term vanishes.
    auto perturbed = [&](auto&& delta) {
      BasicPotential<D> moved = pot;
      for (std::size_t k = 0; k < moved.v.size(); ++k) {
        if (moved.state.storage()[k] == CellState::kActive) moved.v.storage()[k] += delta();
      }
      return dirichlet_energy(c.p, moved);
    };
    std::mt19937 rng(2);
    std::normal_distribution<double> n(0.0, 1.0);
    for (const double scale : {1e-1, 1e-3, 1e-5}) {
      EXPECT_GT(perturbed([&] { return scale * n(rng); }), e0) << scale;
    }
    std::mt19937 rng3(3);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    EXPECT_GT(perturbed([&] { return u(rng3); }), e0);
    // Energy equals the current from the source (V(start) - V(goal) = 1): I = sum g (1 - V_n).
    double current = 0.0;
    testing::for_each_face_neighbour(c.p.geometry(), c.start, [&](const Index<D>& m) {
      current += testing::hm(c.p[c.start], c.p[m]) * (1.0 - pot.v[m]);
    });
    EXPECT_NEAR(e0, current, 1e-8 * current);
  });
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolverField, ::testing::ValuesIn(testing::solver_cases()),
                         testing::solver_case_name);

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
