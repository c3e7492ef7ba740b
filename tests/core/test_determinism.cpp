// SPDX-License-Identifier: Apache-2.0
// Issue 14, finding 1: the same map and options give bit-identical V and path run after run,
// and for every OpenMP thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "core/problems.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf {
namespace {

// A 256 x 256 random-obstacle map (65536 cells: above the parallel threshold, so every
// reduction of the solver runs on all threads), start and goal cleared in opposite corners.
[[maybe_unused]] FitnessMap determinism_map() {
  FitnessMap p = testing::obstacle_map(256, 256, 14, 0.25);
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      p(2 + i, 2 + j) = 1.0;
      p(248 + i, 248 + j) = 1.0;
    }
  }
  return p;
}

[[maybe_unused]] PlanResult plan_with_threads(const FitnessMap& p, int threads) {
  // Asked for explicitly, so that the solve's load guard (solver/solve_threads.hpp) keeps the
  // count on a machine that ctest -j keeps busy: the guarantee is for a given thread count.
  PlanOptions options;
  options.potential.solver_params.threads = threads;
  return plan(p, {4.5, 4.5}, {251.5, 251.5}, options);
}

[[maybe_unused]] bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

[[maybe_unused]] bool same_points(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

TEST(Determinism, BitIdenticalRunToRunAtTwoThreads) {
#if !defined(_OPENMP)
  GTEST_SKIP() << "built without OpenMP: one thread, nothing to compare";
#else
  const FitnessMap p = determinism_map();
  const int saved = omp_get_max_threads();
  const PlanResult first = plan_with_threads(p, 2);
  for (int run = 0; run < 2; ++run) {
    const PlanResult again = plan_with_threads(p, 2);
    EXPECT_EQ(again.potential.report.iterations, first.potential.report.iterations);
    EXPECT_TRUE(same_bits(again.potential.v.storage(), first.potential.v.storage()))
        << "V differs between runs at 2 threads (run " << run << ")";
    EXPECT_TRUE(same_points(again.path.points, first.path.points))
        << "the path differs between runs at 2 threads (run " << run << ")";
  }
  // The count asked for is scoped to the solve: the caller's is back afterwards.
  EXPECT_EQ(omp_get_max_threads(), saved);
#endif
}

// The sums (fixed blocks, solver/ordered_sum.hpp) and the coarse smoother (fixed row blocks,
// mg/levels.cpp) do not depend on the thread count, so neither does V: the thread guard of
// each solve, which picks the count from the machine's load, never changes an answer.
TEST(Determinism, BitIdenticalForEveryThreadCount) {
#if !defined(_OPENMP)
  GTEST_SKIP() << "built without OpenMP";
#else
  const FitnessMap p = determinism_map();
  const int saved = omp_get_max_threads();
  const PlanResult one = plan_with_threads(p, 1);
  EXPECT_EQ(one.potential.report.threads, 1);
  for (const int threads : {2, 3}) {
    const PlanResult other = plan_with_threads(p, threads);
    EXPECT_EQ(other.potential.report.threads, threads);
    EXPECT_EQ(other.potential.report.iterations, one.potential.report.iterations) << threads;
    EXPECT_TRUE(same_bits(other.potential.v.storage(), one.potential.v.storage()))
        << "V differs between 1 and " << threads << " threads";
    EXPECT_TRUE(same_points(other.path.points, one.path.points))
        << "the path differs between 1 and " << threads << " threads";
  }
  EXPECT_EQ(omp_get_max_threads(), saved);
#endif
}

// 384 x 384 (147456 cells): level 1 has more than 32768 nodes, so its Gauss-Seidel is the
// hybrid one over fixed row blocks (the rows coupled across a block border take the Jacobi
// path); V must still be the same bits for every thread count.
TEST(Determinism, BitIdenticalForEveryThreadCountWithBlockedCoarseLevels) {
#if !defined(_OPENMP)
  GTEST_SKIP() << "built without OpenMP";
#else
  FitnessMap p = testing::obstacle_map(384, 384, 29, 0.25);
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      p(2 + i, 2 + j) = 1.0;
      p(376 + i, 376 + j) = 1.0;
    }
  }
  auto plan_at = [&](int threads) {
    PlanOptions options;
    options.potential.solver_params.threads = threads;
    return plan(p, {4.5, 4.5}, {379.5, 379.5}, options);
  };
  const PlanResult one = plan_at(1);
  ASSERT_TRUE(one.potential.report.converged);
  for (const int threads : {2, 3}) {
    const PlanResult other = plan_at(threads);
    EXPECT_EQ(other.potential.report.threads, threads);
    EXPECT_TRUE(same_bits(other.potential.v.storage(), one.potential.v.storage()))
        << "V differs between 1 and " << threads << " threads";
    EXPECT_TRUE(same_points(other.path.points, one.path.points)) << threads;
  }
#endif
}

}  // namespace
}  // namespace ghpf
