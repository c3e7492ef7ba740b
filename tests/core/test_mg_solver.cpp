// SPDX-License-Identifier: Apache-2.0
// The default multigrid on maps large enough to reach its large-level code: coarse levels of
// more than 32768 nodes (threaded hybrid Gauss-Seidel, the parallel restriction), white noise,
// whose block aggregation stalls below level 1 (double pairwise aggregation with third members
// there), and a P = 1e-6 obstacle volume, whose coarse levels fill with negligible Schur
// complement couplings (dropped below 2^-24 of both diagonals). The small maps of
// test_solvers.cpp never get there.
#include <gtest/gtest.h>

#include "field_checks.hpp"
#include "ghpf/potential/potential.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

struct LargeCase {
  const char* name;
  FitnessMap p;
};

std::vector<LargeCase> large_cases() {
  std::vector<LargeCase> out;
  out.push_back({"white_noise", testing::white_noise_map(384, 384, 17)});
  FitnessMap floor = testing::obstacle_map(384, 384, 23, 0.3, 1e-6, false);
  out.push_back({"obstacles_1e-6", floor});
  out.push_back({"obstacles_zero", testing::obstacle_map(384, 384, 29, 0.3)});
  for (LargeCase& c : out) {
    c.p(64, 64) = 1.0;
    c.p(319, 319) = 1.0;
  }
  return out;
}

TEST(Multigrid, LargeLevelsConvergeInFewIterations) {
  for (const LargeCase& c : large_cases()) {
    PotentialOptions o;
    o.solver = "mg";
    o.solver_params.rel_tol = 1e-10;
    const Potential pot = solve_potential(c.p, {64, 64}, {319, 319}, o);
    EXPECT_TRUE(pot.report.converged) << c.name;
    // Grid-independent: 11-21 on every map kind up to 2048^2 (docs/solver.md); 25 leaves room
    // for a tighter tolerance than the benchmark's 1e-8.
    EXPECT_LE(pot.report.iterations, 25) << c.name;
    EXPECT_LE(testing::independent_relative_residual(c.p, pot), 2e-10) << c.name;
  }
}

// 30 % of the voxels at P = 1e-6: sealed pockets that leak only through weak faces, the case
// whose coarse levels grow rows of hundreds of couplings down to 1e-25 (docs/solver.md).
TEST(Multigrid, WeakObstacleVolumeConvergesInFewIterations) {
  FitnessVolume p = testing::obstacle_volume(56, 56, 56, 31, 0.3, false);
  for (double& v : p.storage()) v = v == 0.0 ? 1e-6 : v;
  const VoxelIndex start{4, 4, 4}, goal{51, 51, 51};
  p[start] = 1.0;
  p[goal] = 1.0;
  PotentialOptions o;
  o.solver = "mg";
  o.solver_params.rel_tol = 1e-10;
  const VolumePotential pot = solve_potential(p, start, goal, o);
  EXPECT_TRUE(pot.report.converged);
  EXPECT_LE(pot.report.iterations, 25);
  EXPECT_LE(testing::independent_relative_residual(p, pot), 2e-10);
  // Discrete maximum principle: every V between the sink's 0 and the source's 1.
  for (const double v : pot.v.storage()) ASSERT_TRUE(v >= 0.0 && v <= 1.0) << v;
}

// A one-column and a one-row map: the finest level's row stencils without a west or east
// neighbour, and with neither (nx = 1). Uniform P between start and goal at the two ends: V is
// exactly linear.
TEST(Multigrid, OneCellWideStripsAreLinear) {
  for (const bool column : {true, false}) {
    const int n = 50;
    const FitnessMap p = column ? testing::uniform_map(1, n) : testing::uniform_map(n, 1);
    const CellIndex start{0, 0};
    const CellIndex goal = column ? CellIndex{0, n - 1} : CellIndex{n - 1, 0};
    PotentialOptions o;
    o.solver = "mg";
    o.solver_params.rel_tol = 1e-12;
    const Potential pot = solve_potential(p, start, goal, o);
    ASSERT_TRUE(pot.report.converged) << column;
    for (int k = 0; k < n; ++k) {
      const double v = column ? pot.v(0, k) : pot.v(k, 0);
      EXPECT_NEAR(v, 1.0 - static_cast<double>(k) / (n - 1), 1e-9) << column << " " << k;
    }
  }
}

}  // namespace
}  // namespace ghpf
