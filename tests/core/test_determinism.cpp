// SPDX-License-Identifier: Apache-2.0
// Issue 14, finding 1: the same map and options give bit-identical V and path for a given
// OpenMP thread count, run after run; across thread counts the paths agree within the tolerance
// stated in docs/reliability.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
FitnessMap determinism_map() {
  FitnessMap p = testing::obstacle_map(256, 256, 14, 0.25);
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      p(2 + i, 2 + j) = 1.0;
      p(248 + i, 248 + j) = 1.0;
    }
  }
  return p;
}

PlanResult plan_with_threads(const FitnessMap& p, int threads) {
  // Asked for explicitly, so that the solve's load guard (solver/solve_threads.hpp) keeps the
  // count on a machine that ctest -j keeps busy: the guarantee is for a given thread count.
  PlanOptions options;
  options.potential.solver_params.threads = threads;
  return plan(p, {4.5, 4.5}, {251.5, 251.5}, options);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same_points(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

// Largest distance from a point of `a` to the nearest point of `b`, and back (metres).
double hausdorff(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  auto one_way = [](const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
    double worst = 0.0;
    for (const Vec2& p : from) {
      double best = INFINITY;
      for (const Vec2& q : to) best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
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

TEST(Determinism, OneAndTwoThreadsAgreeWithinTolerance) {
#if !defined(_OPENMP)
  GTEST_SKIP() << "built without OpenMP";
#else
  const FitnessMap p = determinism_map();
  const int saved = omp_get_max_threads();
  const PlanResult one = plan_with_threads(p, 1);
  const PlanResult two = plan_with_threads(p, 2);
  EXPECT_EQ(omp_get_max_threads(), saved);
  EXPECT_EQ(one.potential.report.threads, 1);
  EXPECT_EQ(two.potential.report.threads, 2);
  // V to the solver's tolerance (relative residual 1e-10): far below a cell's V difference.
  double dv = 0.0;
  for (std::size_t k = 0; k < one.potential.v.storage().size(); ++k)
    dv = std::max(dv, std::abs(one.potential.v.storage()[k] - two.potential.v.storage()[k]));
  EXPECT_LT(dv, 1e-6);
  // The stated tolerance (docs/reliability.md): length within 1 %, no point farther than 2
  // cells from the other path.
  EXPECT_NEAR(one.metrics.length, two.metrics.length, 0.01 * one.metrics.length);
  EXPECT_LE(hausdorff(one.path.points, two.path.points), 2.0);
  std::printf("1 vs 2 threads: max |dV| %.3g, lengths %.6f / %.6f m, Hausdorff %.4f m\n", dv,
              one.metrics.length, two.metrics.length, hausdorff(one.path.points, two.path.points));
#endif
}

}  // namespace
}  // namespace ghpf
