// SPDX-License-Identifier: Apache-2.0
// One test body run against every solver behind make_solver (AMGCL's test_solver pattern).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <random>
#include <stop_token>

#include "field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"
#include "problems.hpp"
#include "solvers_under_test.hpp"

namespace ghpf {
namespace {

class EverySolver : public ::testing::TestWithParam<std::string> {
 protected:
  PotentialOptions options() const {
    PotentialOptions o;
    o.solver = GetParam();
    return o;
  }
};

struct Case {
  const char* name;
  FitnessMap p;
  CellIndex start, goal;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"uniform", testing::uniform_map(40, 30), {2, 3}, {35, 25}});
  out.push_back({"white_noise", testing::white_noise_map(48, 48, 7), {1, 1}, {46, 40}});
  FitnessMap obstacles = testing::obstacle_map(50, 40, 11, 0.25);
  obstacles(1, 1) = 1.0;
  obstacles(48, 38) = 1.0;
  out.push_back({"obstacles_zero", obstacles, {1, 1}, {48, 38}});
  FitnessMap contrast = testing::obstacle_map(40, 40, 5, 0.3, 1e-4, false);
  contrast(0, 0) = 1.0;
  contrast(39, 39) = 1.0;
  out.push_back({"obstacles_1e-4", contrast, {0, 0}, {39, 39}});
  return out;
}

TEST_P(EverySolver, IndependentResidualMeetsTolerance) {
  for (const Case& c : cases()) {
    const Potential pot = solve_potential(c.p, c.start, c.goal, options());
    EXPECT_TRUE(pot.report.converged) << c.name;
    EXPECT_LE(pot.report.relative_residual, 1e-10) << c.name;
    // Recomputed from P and V alone; a little slack for the different summation order.
    EXPECT_LE(testing::independent_relative_residual(c.p, pot), 2e-10) << c.name;
  }
}

TEST_P(EverySolver, DiscreteMaximumPrinciple) {
  for (const Case& c : cases()) {
    const Potential pot = solve_potential(c.p, c.start, c.goal, options());
    EXPECT_LE(testing::max_principle_violation(pot), 1e-9) << c.name;
    for (std::size_t k = 0; k < pot.v.size(); ++k) {
      EXPECT_TRUE(pot.v.storage()[k] >= -1e-9 && pot.v.storage()[k] <= 1.0 + 1e-9) << c.name;
    }
  }
}

TEST_P(EverySolver, WarmStartLowersIterations) {
  const Case c = cases()[1];
  const Potential cold = solve_potential(c.p, c.start, c.goal, options());
  // A nearby problem: the same map with a few cells changed, warm-started from the old field.
  FitnessMap changed = c.p;
  changed(20, 20) = 0.0;
  changed(21, 20) = 0.0;
  const Potential fresh = solve_potential(changed, c.start, c.goal, options());
  const Potential warm = solve_potential(changed, c.start, c.goal, options(), {}, &cold.v);
  EXPECT_LT(warm.report.iterations, fresh.report.iterations);
  EXPECT_LT(warm.report.initial_residual, fresh.report.initial_residual);
}

TEST_P(EverySolver, CancellationStopsTheSolve) {
  const Case c = cases()[1];
  std::stop_source stop;
  SolveControl control;
  control.stop = stop.get_token();
  int calls = 0;
  control.progress = [&](int, double) {
    if (++calls == 2) stop.request_stop();
  };
  try {
    solve_potential(c.p, c.start, c.goal, options(), control);
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kCancelled);
  }
  EXPECT_EQ(calls, 2);
}

TEST_P(EverySolver, DisconnectedRegionsAreLeftOutWithoutNaN) {
  FitnessMap p = testing::uniform_map(20, 10);
  for (int j = 0; j < 10; ++j) p(10, j) = 0.0;  // a wall splits the map
  for (int j = 2; j < 5; ++j) {
    for (int i = 3; i < 6; ++i) p(i, j) = i == 3 || i == 5 || j == 2 || j == 4 ? 0.0 : 0.7;
  }  // a sealed pocket (one cell inside) on the start's side
  const Potential pot = solve_potential(p, {1, 1}, {8, 8}, options());
  EXPECT_EQ(pot.excluded_cells, 9u * 10u + 1u);  // the far side of the wall and the pocket
  for (double v : pot.v.storage()) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(pot.state(15, 5), CellState::kExcluded);
  EXPECT_EQ(pot.state(4, 3), CellState::kExcluded);
  EXPECT_EQ(pot.v(15, 5), 1.0);
}

TEST_P(EverySolver, MaxIterationsReportsNotConverged) {
  PotentialOptions o = options();
  o.solver_params.max_iterations = 1;
  const Case c = cases()[1];
  try {
    solve_potential(c.p, c.start, c.goal, o);
    FAIL() << "converged in one iteration?";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotConverged);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver, ::testing::ValuesIn(testing::solvers_under_test()),
                         testing::solver_test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EverySolver);

#ifndef GHPF_TEST_HYPRE_SOLVERS  // solver-independent: once, in core_tests

TEST(Operator, SymmetricAndPositiveDefinite) {
  const FitnessMap p = testing::obstacle_map(30, 20, 3, 0.2);
  FitnessMap q = p;
  q(0, 0) = 1.0;
  q(29, 19) = 1.0;
  const Potential pot = solve_potential(q, {0, 0}, {29, 19});
  const AssembledSystem s = assemble_system(pot.faces, pot.state);
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::size_t size = s.system.size();
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(size), y(size), ax(size), ay(size);
    for (std::size_t k = 0; k < size; ++k) {
      x[k] = s.system.unknown[k] ? n(rng) : 0.0;
      y[k] = s.system.unknown[k] ? n(rng) : 0.0;
    }
    apply(s.system, x, ax);
    apply(s.system, y, ay);
    double xay = 0, yax = 0, xax = 0;
    for (std::size_t k = 0; k < size; ++k) {
      xay += x[k] * ay[k];
      yax += y[k] * ax[k];
      xax += x[k] * ax[k];
    }
    EXPECT_NEAR(xay, yax, 1e-10 * std::abs(xay) + 1e-12);
    EXPECT_GT(xax, 0.0);
  }
}

TEST(Operator, UnknownSolverIsAUsageError) {
  try {
    make_solver("nope");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}
#endif

}  // namespace
}  // namespace ghpf
