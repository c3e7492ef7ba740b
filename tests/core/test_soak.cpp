// SPDX-License-Identifier: Apache-2.0
// Issue 14: a soak of 1,000 plans in one process through the C++ API, one in four with a bad
// input (NaN or out-of-range P, a start outside the map or in a wall, start = goal, a sealed
// goal): every bad one is refused with a ghpf::Error of the documented kind, and resident
// memory stays flat (under ASan, LeakSanitizer checks the rest at exit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "core/problems.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Resident set size in KiB from /proc/self/statm (0 where there is none).
long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * 4;  // 4 KiB pages on the Linux targets ghpf supports
}

TEST(Soak, ThousandPlansWithBadInputsMixedInStayFlat) {
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> pick(0, 7);
  long after_warmup = 0;
  int refused = 0, planned = 0;
  for (int run = 0; run < 1000; ++run) {
    if (run == 100) after_warmup = resident_kib();
    FitnessMap p = testing::obstacle_map(48, 40, static_cast<std::uint32_t>(run), 0.15);
    Vec2 start{2.5, 2.5}, goal{45.5, 37.5};
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) {
        p(1 + i, 1 + j) = 1.0;
        p(43 + i, 35 + j) = 1.0;
      }
    }
    ErrorCode expected = ErrorCode::kInternal;  // kInternal: a good input, must plan
    switch (run % 4 == 3 ? pick(rng) : -1) {
      case 0:
        p(10, 10) = std::numeric_limits<double>::quiet_NaN(), expected = ErrorCode::kInvalidMap;
        break;
      case 1:
        p(20, 5) = 1.5, expected = ErrorCode::kInvalidMap;
        break;
      case 2:
        start = {-3.0, 2.0}, expected = ErrorCode::kInvalidProblem;
        break;
      case 3:
        p(2, 2) = 0.0, expected = ErrorCode::kInvalidProblem;
        break;
      case 4:
        goal = start, expected = ErrorCode::kInvalidProblem;
        break;
      case 5:  // the goal sealed in by walls
        for (int i = 41; i < 48; ++i) p(i, 33) = 0.0;
        for (int j = 33; j < 40; ++j) p(41, j) = 0.0;
        expected = ErrorCode::kNoPath;
        break;
      case 6:
        p(30, 30) = -0.25, expected = ErrorCode::kInvalidMap;
        break;
      case 7:
        goal = {100.0, 100.0}, expected = ErrorCode::kInvalidProblem;
        break;
      default:
        break;
    }
    try {
      const PlanResult r = plan(p, start, goal);
      EXPECT_EQ(expected, ErrorCode::kInternal) << "run " << run << " planned a bad input";
      EXPECT_TRUE(r.path.reached_goal()) << "run " << run;
      ++planned;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), expected) << "run " << run << ": " << e.what();
      ++refused;
    }
  }
  const long end = resident_kib();
  std::printf("soak: %d planned, %d refused, RSS %ld KiB after 100 plans, %ld KiB after 1000\n",
              planned, refused, after_warmup, end);
  EXPECT_GT(refused, 200);
  // Flat: the last 900 plans may not grow the process by more than 8 MiB (allocator slack).
  // Under AddressSanitizer resident memory says nothing (its quarantine keeps up to 256 MB of
  // freed blocks resident: +234 MB over these 900 plans); LeakSanitizer checks leaks at exit.
  if (after_warmup > 0 && !kAddressSanitizer) {
    EXPECT_LT(end - after_warmup, 8 * 1024);
  }
}

}  // namespace
}  // namespace ghpf
