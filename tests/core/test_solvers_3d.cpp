// SPDX-License-Identifier: Apache-2.0
// The solver test body on 3D 7-point systems (nz > 1), run against every solver.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <random>
#include <stop_token>

#include "ghpf/error.hpp"
#include "ghpf/solver/solver.hpp"
#include "problems_3d.hpp"
#include "solvers_under_test.hpp"

namespace ghpf {
namespace {

using testing::Problem3d;

class EverySolver3d : public ::testing::TestWithParam<std::string> {
 protected:
  SolveReport solve(const Problem3d& q, std::vector<double>& x, const SolverParams& params = {},
                    const SolveControl& control = {}) const {
    return make_solver(GetParam())->solve(q.system, q.rhs, x, params, control);
  }
};

struct Case3d {
  const char* name;
  Problem3d q;
};

std::vector<Case3d> cases_3d() {
  std::vector<Case3d> out;
  out.push_back({"uniform", testing::random_problem_3d(14, 1, 0.0, 0.0, 1.0)});
  out.push_back({"white_noise", testing::random_problem_3d(16, 2, 0.0, 0.0, 0.01)});
  out.push_back({"obstacles_zero", testing::random_problem_3d(18, 3, 0.3)});
  out.push_back({"obstacles_1e-6", testing::random_problem_3d(16, 4, 0.3, 1e-6, 1.0)});
  // A thin slab (nz = 2) with obstacles: the smallest 3D case, coarsened mostly in-plane.
  Problem3d flat;
  flat.nx = 24;
  flat.ny = 20;
  flat.nz = 2;
  flat.p.assign(24 * 20 * 2, 1.0);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : flat.p) v = u(rng) < 0.25 ? 0.0 : 0.1 + 0.9 * u(rng);
  flat.p[flat.index(0, 0, 0)] = flat.p[flat.index(23, 19, 1)] = 1.0;
  testing::assemble(flat, flat.index(0, 0, 0), flat.index(23, 19, 1));
  out.push_back({"slab_obstacles", flat});
  return out;
}

TEST_P(EverySolver3d, IndependentResidualMeetsTolerance) {
  for (const Case3d& c : cases_3d()) {
    std::vector<double> x(c.q.p.size(), 0.0);
    const SolveReport r = solve(c.q, x);
    EXPECT_TRUE(r.converged) << c.name;
    EXPECT_LE(r.relative_residual, 1e-10) << c.name;
    EXPECT_LE(testing::independent_relative_residual_3d(c.q, x), 2e-10) << c.name;
  }
}

TEST_P(EverySolver3d, SinkIsReachedAndMaximumPrincipleHolds) {
  for (const Case3d& c : cases_3d()) {
    std::vector<double> x(c.q.p.size(), 0.0);
    solve(c.q, x);
    EXPECT_LE(testing::max_principle_violation_3d(c.q, x), 1e-9) << c.name;
    double lo = 1.0, hi = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!c.q.system.unknown[k]) continue;
      lo = std::min(lo, x[k]);
      hi = std::max(hi, x[k]);
    }
    EXPECT_GE(lo, -1e-9) << c.name;
    EXPECT_LE(hi, 1.0 + 1e-9) << c.name;
    EXPECT_LT(lo, 0.5) << c.name << ": the sink is not connected, the field is flat";
  }
}

TEST_P(EverySolver3d, WarmStartLowersIterations) {
  Problem3d q = testing::random_problem_3d(16, 7, 0.2);
  std::vector<double> old_x(q.p.size(), 0.0);
  solve(q, old_x);
  // Two cells blocked: a nearby problem, warm-started from the old field.
  q.p[q.index(8, 8, 8)] = q.p[q.index(9, 8, 8)] = 0.0;
  testing::assemble(q, q.index(1, 1, 1), q.index(14, 14, 14));
  std::vector<double> fresh(q.p.size(), 0.0);
  std::vector<double> warm = old_x;
  const SolveReport rf = solve(q, fresh);
  const SolveReport rw = solve(q, warm);
  EXPECT_LT(rw.iterations, rf.iterations);
  EXPECT_LT(rw.initial_residual, rf.initial_residual);
  EXPECT_LE(testing::independent_relative_residual_3d(q, warm), 2e-10);
}

TEST_P(EverySolver3d, CancellationStopsTheSolve) {
  const Problem3d q = testing::random_problem_3d(16, 8, 0.2);
  std::vector<double> x(q.p.size(), 0.0);
  std::stop_source stop;
  SolveControl control;
  control.stop = stop.get_token();
  int calls = 0;
  control.progress = [&](int, double) {
    if (++calls == 2) stop.request_stop();
  };
  try {
    solve(q, x, {}, control);
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kCancelled);
  }
  EXPECT_EQ(calls, 2);
}

TEST_P(EverySolver3d, CellsLeftOutAreUntouchedAndFinite) {
  Problem3d q = testing::random_problem_3d(12, 9, 0.0, 0.0, 0.5);
  for (int k = 0; k < 12; ++k) {
    for (int j = 0; j < 12; ++j) q.p[q.index(6, j, k)] = 0.0;  // a wall splits the box
  }
  q.p[q.index(10, 10, 10)] = 1.0;
  testing::assemble(q, q.index(1, 1, 1), q.index(4, 10, 10));
  std::vector<double> x(q.p.size(), 0.25);
  const SolveReport r = solve(q, x);
  EXPECT_TRUE(r.converged);
  for (std::size_t c = 0; c < x.size(); ++c) {
    EXPECT_TRUE(std::isfinite(x[c]));
    if (!q.system.unknown[c]) {
      EXPECT_EQ(x[c], 0.25);
    }
  }
  EXPECT_EQ(q.system.unknown[q.index(9, 5, 5)], 0);  // the far side is not part of the system
  EXPECT_LE(testing::independent_relative_residual_3d(q, x), 2e-10);
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver3d, ::testing::ValuesIn(testing::solvers_under_test()),
                         testing::solver_test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EverySolver3d);

#ifndef GHPF_TEST_HYPRE_SOLVERS  // solver-independent: once, in core_tests

TEST(Operator3d, SymmetricAndPositiveDefinite) {
  const Problem3d q = testing::random_problem_3d(10, 10, 0.2);
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::size_t size = q.system.size();
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(size), y(size), ax(size), ay(size);
    for (std::size_t k = 0; k < size; ++k) {
      x[k] = q.system.unknown[k] ? n(rng) : 0.0;
      y[k] = q.system.unknown[k] ? n(rng) : 0.0;
    }
    apply(q.system, x, ax);
    apply(q.system, y, ay);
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

TEST(Operator3d, ApplyMatchesTheFluxBalance) {
  // A x recomputed from P: the 7-point flux balance, including the Dirichlet neighbours' share.
  const Problem3d q = testing::random_problem_3d(9, 11, 0.25);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(q.p.size()), ax(q.p.size());
  for (double& v : x) v = u(rng);
  apply(q.system, x, ax);
  const std::vector<double> v = testing::full_field(q, x);
  for (int k = 0; k < q.nz; ++k) {
    for (int j = 0; j < q.ny; ++j) {
      for (int i = 0; i < q.nx; ++i) {
        const std::size_t c = q.index(i, j, k);
        if (!q.system.unknown[c]) continue;
        double flux = 0.0;
        testing::for_each_neighbour(q, i, j, k, [&](std::size_t d, double g) {
          flux += g * (v[c] - (std::isnan(q.fixed_value[d]) ? v[d] : 0.0));
        });
        EXPECT_NEAR(ax[c], flux, 1e-12) << i << "," << j << "," << k;
      }
    }
  }
}

#endif

}  // namespace
}  // namespace ghpf
