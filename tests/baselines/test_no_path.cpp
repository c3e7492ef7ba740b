// SPDX-License-Identifier: Apache-2.0
// Every planner says "no path" the same way: Error with ErrorCode::kNoPath, before any path; and
// every planner refuses a bad problem with ErrorCode::kInvalidProblem.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/problems.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/dstar_lite.hpp"
#include "ghpf/baselines/fast_marching.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::baselines {
namespace {

using Planner = std::function<void(const FitnessMap&, Vec2, Vec2)>;

std::vector<std::pair<std::string, Planner>> planners() {
  const auto cell = [](const FitnessMap& p, Vec2 x) { return locate(p.geometry(), x, "point"); };
  return {
      {"ghpf", [](const FitnessMap& p, Vec2 s, Vec2 t) { plan(p, s, t); }},
      {"astar", [cell](const FitnessMap& p, Vec2 s, Vec2 t) { astar(p, cell(p, s), cell(p, t)); }},
      {"dstar_lite", [cell](const FitnessMap& p, Vec2 s,
                            Vec2 t) { DStarLite(p, cell(p, s), cell(p, t)).plan(); }},
      {"fmm1", [](const FitnessMap& p, Vec2 s, Vec2 t) { fast_marching_path(p, s, t, 1); }},
      {"fmm2", [](const FitnessMap& p, Vec2 s, Vec2 t) { fast_marching_path(p, s, t, 2); }},
  };
}

ErrorCode code_of(const Planner& run, const FitnessMap& p, Vec2 s, Vec2 t) {
  try {
    run(p, s, t);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;  // no error at all: reported as a mismatch below
}

TEST(NoPath, EveryPlannerReportsTheSameCode) {
  FitnessMap p = testing::uniform_map(12, 8, 0.8);
  for (int j = 0; j < 8; ++j) p(6, j) = 0.0;
  for (const auto& [name, run] : planners()) {
    EXPECT_EQ(code_of(run, p, {1.5, 1.5}, {10.5, 6.5}), ErrorCode::kNoPath) << name;
  }
}

TEST(NoPath, ACornerTouchIsNoPassage) {
  // Cells (5, 3) and (6, 4) meet only at a corner; the wall is otherwise closed.
  FitnessMap p = testing::uniform_map(12, 8, 0.8);
  for (int j = 0; j < 8; ++j) p(6, j) = 0.0;
  p(6, 4) = 0.7;  // a pocket in the wall, open only to the east
  p(5, 4) = 0.0;
  p(5, 3) = 0.7;
  for (const auto& [name, run] : planners()) {
    EXPECT_EQ(code_of(run, p, {1.5, 1.5}, {10.5, 6.5}), ErrorCode::kNoPath) << name;
  }
}

TEST(NoPath, BadProblemsAreInvalidForEveryPlanner) {
  FitnessMap p = testing::uniform_map(10, 10, 1.0);
  p(3, 3) = 0.0;
  for (const auto& [name, run] : planners()) {
    EXPECT_EQ(code_of(run, p, {3.5, 3.5}, {8.5, 8.5}), ErrorCode::kInvalidProblem) << name;
    EXPECT_EQ(code_of(run, p, {1.5, 1.5}, {3.5, 3.5}), ErrorCode::kInvalidProblem) << name;
    EXPECT_EQ(code_of(run, p, {1.5, 1.5}, {1.6, 1.6}), ErrorCode::kInvalidProblem) << name;
    EXPECT_EQ(code_of(run, p, {-1.0, 1.5}, {8.5, 8.5}), ErrorCode::kInvalidProblem) << name;
  }
}

}  // namespace
}  // namespace ghpf::baselines
