// SPDX-License-Identifier: Apache-2.0
// Issue 20: the thread count of a solve as a pure function of the load, the cores and the
// problem size (solver/solve_threads.hpp). Decisions only: tests never assert timings.
#include <gtest/gtest.h>

#include "solver/solve_threads.hpp"

namespace ghpf::detail {
namespace {

ThreadInputs inputs(int requested, int cores, int others, std::size_t cells) {
  ThreadInputs in;
  in.requested = requested;
  in.cores = cores;
  in.runnable_others = others;
  in.cells = cells;
  return in;
}

constexpr std::size_t kLarge = 1000 * 1000;

TEST(SolveThreads, IdleMachineLargeProblemUsesEveryThreadAsked) {
  EXPECT_EQ(solve_thread_count(inputs(2, 2, 0, kLarge)), 2);
  EXPECT_EQ(solve_thread_count(inputs(8, 8, 0, kLarge)), 8);
  EXPECT_EQ(solve_thread_count(inputs(2, 2, 0, kSolveParallelMin)), 2);
}

TEST(SolveThreads, SmallProblemRunsOnOneThread) {
  EXPECT_EQ(solve_thread_count(inputs(2, 2, 0, kSolveParallelMin - 1)), 1);
  EXPECT_EQ(solve_thread_count(inputs(16, 16, 0, 256 * 256)), 1);
}

TEST(SolveThreads, OversubscribedMachineGivesUpThreads) {
  // A `yes` beside a 2-thread solve on 2 cores: 3 runnable threads for 2 cores.
  EXPECT_EQ(solve_thread_count(inputs(2, 2, 1, kLarge)), 1);
  // A build with more jobs than cores: never below one thread.
  EXPECT_EQ(solve_thread_count(inputs(2, 2, 6, kLarge)), 1);
  // What the others leave free, no more than asked.
  EXPECT_EQ(solve_thread_count(inputs(8, 8, 3, kLarge)), 5);
  EXPECT_EQ(solve_thread_count(inputs(4, 8, 3, kLarge)), 4);
}

TEST(SolveThreads, NeverMoreThanAsked) {
  EXPECT_EQ(solve_thread_count(inputs(1, 16, 0, kLarge)), 1);
  EXPECT_EQ(solve_thread_count(inputs(0, 2, 0, kLarge)), 1);  // a nonsense count: one thread
  EXPECT_EQ(solve_thread_count(inputs(2, 4, 0, kLarge)), 2);
}

TEST(SolveThreads, ExplicitCountIsObeyed) {
  // OMP_NUM_THREADS (or SolverParams::threads) set: kept on a loaded machine and a small map,
  // also above the cores, so that runs with a fixed count stay bit-identical (issue 14).
  for (const ThreadInputs& base :
       {inputs(2, 2, 5, kLarge), inputs(2, 2, 0, 64), inputs(4, 2, 0, kLarge)}) {
    ThreadInputs in = base;
    in.explicit_count = true;
    EXPECT_EQ(solve_thread_count(in), in.requested);
  }
}

TEST(SolveThreads, NegativeLoadCountsAsNone) {
  EXPECT_EQ(solve_thread_count(inputs(2, 2, -3, kLarge)), 2);
}

TEST(SolveThreads, LoadReadIsSane) {
  // Whatever the machine does: a count, never negative (0 where /proc is missing).
  EXPECT_GE(runnable_other_threads(), 0);
}

}  // namespace
}  // namespace ghpf::detail
