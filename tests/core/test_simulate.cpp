// SPDX-License-Identifier: Apache-2.0
// The policy agent against path replay under kicks and drift (section II, property 4; Fig. 9).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/simulate.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

struct Problem {
  FitnessMap p;
  Vec2 start, goal;
  PlanResult plan;
};

Problem make_problem(FitnessMap p, Vec2 start, Vec2 goal, double floor = 0.0) {
  PlanOptions o;
  o.potential.floor = floor;
  PlanResult r = plan(p, start, goal, o);
  return {std::move(p), start, goal, std::move(r)};
}

// replays[0] tracks the GHPF path, replays[1] replays its motion open-loop.
SimulationResult run(const Problem& pr, const SimulateOptions& o) {
  const std::vector<ReplayPath> replays{{"track", pr.plan.path.points, ReplayMode::kTrack},
                                        {"open-loop", pr.plan.path.points, ReplayMode::kOpenLoop}};
  return simulate(pr.p, pr.plan.potential, pr.start, pr.goal, pr.plan.path.points, replays, o);
}

// Distance from x to a polyline.
double distance_to(const std::vector<Vec2>& line, Vec2 x) {
  double best = norm(x - line.front());
  for (std::size_t k = 1; k < line.size(); ++k) {
    const Vec2 a = line[k - 1];
    const Vec2 d = line[k] - a;
    const double dd = dot(d, d);
    const double f = dd > 0.0 ? std::clamp(dot(x - a, d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(x - (a + f * d)));
  }
  return best;
}

// A wall across the map with one gap of `gap` cells, off the straight line from start to goal.
FitnessMap narrow_passage(int gap) {
  FitnessMap p = testing::uniform_map(60, 40, 1.0);
  for (int j = 0; j < 40; ++j) {
    if (j >= 26 && j < 26 + gap) continue;
    p(30, j) = p(31, j) = 0.0;
  }
  return p;
}

TEST(Simulate, NoDisturbanceFollowsTheTracedPath) {
  const Problem pr = make_problem(narrow_passage(3), {10.5, 10.5}, {50.5, 12.5});
  SimulateOptions o;
  o.trials = 3;
  o.recorded_trials = 3;
  const SimulationResult r = run(pr, o);
  EXPECT_EQ(r.policy.success_rate, 1.0);
  EXPECT_EQ(r.replays.at(0).success_rate, 1.0);
  EXPECT_EQ(r.replays.at(1).success_rate, 1.0);
  // The look-ahead traces start from points of the previous one: the same streamline up to the
  // RK4 error of restarting it (0.05 cell here).
  for (const TrialResult& t : r.policy.trials) {
    EXPECT_EQ(t.kicks, 0);
    EXPECT_LE(t.max_deviation, 0.05);
    for (const Vec2& x : t.trajectory) EXPECT_LE(distance_to(pr.plan.path.points, x), 0.05);
    // Own motion at 1 m/s: time and distance agree with the path's length to a cell.
    EXPECT_NEAR(t.travelled, pr.plan.metrics.length, 1.0);
    EXPECT_NEAR(t.time, t.travelled, 0.25 + 1e-9);
    EXPECT_TRUE(std::isfinite(t.risk));
  }
  // A tracker cuts corners by at most its look-ahead; the open-loop replay is the path itself.
  EXPECT_LE(r.replays[0].max_deviation, r.lookahead);
  EXPECT_LE(r.replays[1].max_deviation, 1e-9);
}

TEST(Simulate, DeterministicAndTrialsIndependentOfTheirCount) {
  const Problem pr = make_problem(narrow_passage(3), {10.5, 10.5}, {50.5, 12.5});
  SimulateOptions o;
  o.trials = 12;
  o.kick_size = 1.0;
  o.kick_rate = 0.1;
  o.seed = 42;
  const SimulationResult a = run(pr, o);
  const SimulationResult b = run(pr, o);
  o.trials = 5;
  const SimulationResult c = run(pr, o);
  int kicked = 0;
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(a.policy.trials[k].time, b.policy.trials[k].time);
    EXPECT_EQ(a.policy.trials[k].risk, b.policy.trials[k].risk);
    EXPECT_EQ(a.replays[0].trials[k].outcome, b.replays[0].trials[k].outcome);
    if (k < 5) {
      EXPECT_EQ(a.policy.trials[k].time, c.policy.trials[k].time);
    }
    kicked += a.policy.trials[k].kicks;
  }
  EXPECT_GT(kicked, 0);
}

TEST(Simulate, SameKicksForEveryAgent) {
  // Open map, kicks per second: both agents reach the goal; the k-th kick has the same time, so
  // in the time both are out the counts agree, and a longer trial has at least as many kicks.
  const Problem pr = make_problem(testing::uniform_map(40, 40), {5.5, 5.5}, {34.5, 30.5});
  SimulateOptions o;
  o.trials = 20;
  o.kick_size = 0.5;
  o.kick_rate = 0.2;
  o.kick_rate_unit = KickRateUnit::kPerSecond;
  const SimulationResult r = run(pr, o);
  for (std::size_t k = 0; k < 20; ++k) {
    const TrialResult& a = r.policy.trials[k];
    const TrialResult& b = r.replays[0].trials[k];
    ASSERT_EQ(a.outcome, TrialOutcome::kReached);
    ASSERT_EQ(b.outcome, TrialOutcome::kReached);
    if (a.time < b.time) {
      EXPECT_LE(a.kicks, b.kicks);
    } else if (b.time < a.time) {
      EXPECT_LE(b.kicks, a.kicks);
    } else {
      EXPECT_EQ(a.kicks, b.kicks);
    }
  }
}

// Paired trials (the same kicks) on the narrow passage: the number of trials only one agent of
// the pair succeeds in (McNemar). With no difference between the agents these discordant pairs
// split evenly, so a lead of 3 standard deviations (3 sqrt(discordant)) is asked, on three seeds:
// the test checks a real effect, not one lucky stream.
struct Paired {
  double first_only = 0.0;
  double second_only = 0.0;
};
Paired paired(const AgentSummary& a, const AgentSummary& b) {
  Paired out;
  for (std::size_t k = 0; k < a.trials.size(); ++k) {
    const bool x = a.trials[k].outcome == TrialOutcome::kReached;
    const bool y = b.trials[k].outcome == TrialOutcome::kReached;
    out.first_only += x && !y;
    out.second_only += y && !x;
  }
  return out;
}

TEST(Simulate, PolicyBeatsOpenLoopReplayThroughANarrowPassage) {
  const Problem pr = make_problem(narrow_passage(3), {10.5, 10.5}, {50.5, 12.5});
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    SimulateOptions o;
    o.trials = 200;
    o.seed = seed;
    o.kick_size = 1.5;
    o.kick_rate = 0.15;
    const SimulationResult r = run(pr, o);
    const AgentSummary& open_loop = r.replays[1];
    const Paired d = paired(r.policy, open_loop);
    EXPECT_GT(d.first_only - d.second_only, 3.0 * std::sqrt(d.first_only + d.second_only)) << seed;
    EXPECT_GT(r.policy.success_rate, open_loop.success_rate) << seed;
    // Measured, not a claim of the paper (docs/simulate.md): a tracker that steers back to the
    // path does better still, since the policy has no pull back across its streamlines. Only
    // that the tracker is no worse is asked here.
    EXPECT_GE(r.replays[0].success_rate, r.policy.success_rate) << seed;
  }
}

// A corridor between two P = 0 blocks; kicks throw the agents into them.
FitnessMap corridor() {
  FitnessMap p = testing::uniform_map(40, 13, 1.0);
  for (int i = 8; i < 32; ++i) {
    for (int j = 0; j < 13; ++j) {
      if (j < 5 || j > 7) p(i, j) = 0.0;
    }
  }
  return p;
}

TEST(Simulate, KicksIntoWallsFailReplayButThePolicyWithAFloorRecovers) {
  SimulateOptions o;
  o.trials = 100;
  o.kick_size = 2.0;
  o.kick_rate = 0.3;
  const int kCollision = static_cast<int>(TrialOutcome::kCollision);
  const int kStuck = static_cast<int>(TrialOutcome::kStuck);
  // Solid walls: a kick into P = 0 is a collision, for every agent.
  const Problem plain = make_problem(corridor(), {2.5, 6.5}, {37.5, 6.5});
  const SimulationResult solid = run(plain, o);
  EXPECT_GT(solid.replays[0].outcome_counts[kCollision], 10);
  EXPECT_GT(solid.replays[1].outcome_counts[kCollision], 10);
  EXPECT_GT(solid.policy.outcome_counts[kCollision], 10);
  // Soft walls (Fig. 9): without a floor u = 0 inside the blocks and the policy agent is stuck
  // there; with one the field exists inside and it is never stuck.
  o.walls = WallRule::kSoft;
  const SimulationResult no_floor = run(plain, o);
  EXPECT_GT(no_floor.policy.outcome_counts[kStuck], 30);
  const Problem floored = make_problem(corridor(), {2.5, 6.5}, {37.5, 6.5}, 1e-3);
  const SimulationResult soft = run(floored, o);
  EXPECT_EQ(soft.policy.outcome_counts[kStuck], 0);
  const Paired gain = paired(soft.policy, no_floor.policy);
  EXPECT_GT(gain.first_only - gain.second_only,
            3.0 * std::sqrt(gain.first_only + gain.second_only));
  // The open-loop replay carries on inside the block where a kick put it.
  EXPECT_GT(soft.replays[1].outcome_counts[kCollision], 10);
  EXPECT_GT(soft.policy.success_rate, soft.replays[1].success_rate);
}

ErrorCode error_of(const Problem& pr, SimulateOptions o) {
  try {
    run(pr, o);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

TEST(Simulate, BadInputsAreClearErrors) {
  const Problem pr = make_problem(testing::uniform_map(10, 10), {1.5, 1.5}, {8.5, 8.5});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SimulateOptions o;
  o.trials = 0;
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  o = {};
  o.speed = nan;
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  o = {};
  o.kick_size = -1.0;
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  o = {};
  o.kick_rate = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  o = {};
  o.dt = 5.0;  // 5 m per step on a 1 m grid
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  o = {};
  const DriftField wrong(GridGeometry{3, 3, 1.0, {}}, Vec2{0.0, 0.0});
  o.drift = &wrong;
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  try {
    const std::vector<ReplayPath> empty{{"nothing", {}}};
    simulate(pr.p, pr.plan.potential, pr.start, pr.goal, pr.plan.path.points, empty, {});
    FAIL() << "an empty replay path was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
    EXPECT_NE(std::string(e.what()).find("nothing"), std::string::npos);
  }
}

TEST(Simulate, ATailwindShortensTheTime) {
  // Drift 0.5 m/s along the straight path at 1 m/s own speed: time = length / 1.5 for every
  // agent (the policy agent stays on the axis by symmetry), to a step and the goal radius.
  const Problem pr = make_problem(testing::uniform_map(40, 20), {3.5, 10.5}, {36.5, 10.5});
  const DriftField wind = uniform_drift(pr.p.geometry(), Vec2{0.5, 0.0});
  SimulateOptions o;
  o.trials = 2;
  o.drift = &wind;
  const SimulationResult r = run(pr, o);
  const double expected = (pr.plan.metrics.length - 1.0) / 1.5;  // stops one cell short
  for (const AgentSummary* a : {&r.policy, &r.replays[0], &r.replays[1]}) {
    EXPECT_EQ(a->success_rate, 1.0) << a->name;
    EXPECT_NEAR(a->mean_time, expected, 0.5) << a->name;
  }
}

}  // namespace
}  // namespace ghpf
