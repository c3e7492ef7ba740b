// SPDX-License-Identifier: Apache-2.0
// The policy agent against path replay under kicks and drift (section II, property 4; Fig. 9),
// on maps and in volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dimensions.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/simulate.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

using testing::at;
using testing::BothDimensions;

template <class T>
class SimulateDims : public ::testing::Test {};
TYPED_TEST_SUITE(SimulateDims, BothDimensions);

template <int D>
struct Problem {
  Fitness<D> p;
  Vec<D> start, goal;
  BasicPlanResult<D> plan;
};

template <int D>
Problem<D> make_problem(Fitness<D> p, const Vec<D>& start, const Vec<D>& goal, double floor = 0.0) {
  PlanOptions o;
  o.potential.floor = floor;
  BasicPlanResult<D> r = plan(p, start, goal, o);
  return {std::move(p), start, goal, std::move(r)};
}

// replays[0] tracks the GHPF path, replays[1] replays its motion open-loop.
template <int D>
BasicSimulationResult<D> run(const Problem<D>& pr, const BasicSimulateOptions<D>& o) {
  const std::vector<BasicReplayPath<D>> replays{
      {"track", pr.plan.path.points, ReplayMode::kTrack},
      {"open-loop", pr.plan.path.points, ReplayMode::kOpenLoop}};
  return simulate(pr.p, pr.plan.potential, pr.start, pr.goal, pr.plan.path.points, replays, o);
}

// Distance from x to a polyline.
template <int D>
double distance_to(const std::vector<Vec<D>>& line, const Vec<D>& x) {
  double best = norm(x - line.front());
  for (std::size_t k = 1; k < line.size(); ++k) {
    const Vec<D> a = line[k - 1];
    const Vec<D> d = line[k] - a;
    const double dd = dot(d, d);
    const double f = dd > 0.0 ? std::clamp(dot(x - a, d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(x - (a + f * d)));
  }
  return best;
}

// An open map of nx x ny cells, or a volume of nx x ny x nz voxels.
template <int D>
Fitness<D> open_grid(int nx, int ny, int nz) {
  if constexpr (D == 2) {
    return testing::uniform_map(nx, ny);
  } else {
    return testing::uniform_volume(nx, ny, nz);
  }
}

// A wall across the grid with one gap of `gap` cells, off the straight line from start to goal:
// a slot in a map's wall, a gap x gap hole through a volume's (5 voxels tall).
template <int D>
Fitness<D> narrow_passage(int gap) {
  Fitness<D> p = open_grid<D>(60, 40, 5);
  for (std::size_t c = 0; c < p.size(); ++c) {
    const Index<D> v = p.geometry().cell_of_index(c);
    if (v.i != 30 && v.i != 31) continue;
    bool in_gap = v.j >= 26 && v.j < 26 + gap;
    if constexpr (D == 3) in_gap = in_gap && v.k >= 1 && v.k < 1 + gap;
    if (!in_gap) p.storage()[c] = 0.0;
  }
  return p;
}

template <int D>
Problem<D> passage_problem(int gap = 3) {
  return make_problem(narrow_passage<D>(gap), at<D>(10.5, 10.5, 2.5), at<D>(50.5, 12.5, 2.5));
}

TYPED_TEST(SimulateDims, NoDisturbanceFollowsTheTracedPath) {
  constexpr int D = TypeParam::value;
  const Problem<D> pr = passage_problem<D>();
  BasicSimulateOptions<D> o;
  o.trials = 3;
  o.recorded_trials = 3;
  const BasicSimulationResult<D> r = run(pr, o);
  EXPECT_EQ(r.policy.success_rate, 1.0);
  EXPECT_EQ(r.replays.at(0).success_rate, 1.0);
  EXPECT_EQ(r.replays.at(1).success_rate, 1.0);
  // The look-ahead traces start from points of the previous one: the same streamline up to the
  // RK4 error of restarting it (0.05 cell here).
  for (const BasicTrialResult<D>& t : r.policy.trials) {
    EXPECT_EQ(t.kicks, 0);
    EXPECT_LE(t.max_deviation, 0.05);
    for (const Vec<D>& x : t.trajectory) EXPECT_LE(distance_to(pr.plan.path.points, x), 0.05);
    // Own motion at 1 m/s: time and distance agree with the path's length to a cell.
    EXPECT_NEAR(t.travelled, pr.plan.metrics.length, 1.0);
    EXPECT_NEAR(t.time, t.travelled, 0.25 + 1e-9);
    EXPECT_TRUE(std::isfinite(t.risk));
  }
  // A tracker cuts corners by at most its look-ahead; the open-loop replay is the path itself.
  EXPECT_LE(r.replays[0].max_deviation, r.lookahead);
  EXPECT_LE(r.replays[1].max_deviation, 1e-9);
}

TYPED_TEST(SimulateDims, DeterministicAndTrialsIndependentOfTheirCount) {
  constexpr int D = TypeParam::value;
  const Problem<D> pr = passage_problem<D>();
  BasicSimulateOptions<D> o;
  o.trials = 12;
  o.kick_size = 1.0;
  o.kick_rate = 0.1;
  o.seed = 42;
  o.recorded_trials = 12;
  const BasicSimulationResult<D> a = run(pr, o);
  const BasicSimulationResult<D> b = run(pr, o);
  o.trials = 5;
  const BasicSimulationResult<D> c = run(pr, o);
  int kicked = 0;
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(a.policy.trials[k].time, b.policy.trials[k].time);
    EXPECT_EQ(a.policy.trials[k].risk, b.policy.trials[k].risk);
    EXPECT_EQ(a.replays[0].trials[k].outcome, b.replays[0].trials[k].outcome);
    // The same seed, the same bytes: every recorded position of every agent.
    EXPECT_EQ(a.policy.trials[k].trajectory, b.policy.trials[k].trajectory);
    EXPECT_EQ(a.replays[1].trials[k].trajectory, b.replays[1].trials[k].trajectory);
    if (k < 5) {
      EXPECT_EQ(a.policy.trials[k].time, c.policy.trials[k].time);
      EXPECT_EQ(a.policy.trials[k].trajectory, c.policy.trials[k].trajectory);
    }
    kicked += a.policy.trials[k].kicks;
  }
  EXPECT_GT(kicked, 0);
}

TYPED_TEST(SimulateDims, SameKicksForEveryAgent) {
  // Open map, kicks per second: both agents reach the goal; the k-th kick has the same time, so
  // in the time both are out the counts agree, and a longer trial has at least as many kicks.
  constexpr int D = TypeParam::value;
  const Problem<D> pr =
      make_problem(open_grid<D>(40, 40, 12), at<D>(5.5, 5.5, 3.5), at<D>(34.5, 30.5, 8.5));
  BasicSimulateOptions<D> o;
  o.trials = 20;
  o.kick_size = 0.5;
  o.kick_rate = 0.2;
  o.kick_rate_unit = KickRateUnit::kPerSecond;
  const BasicSimulationResult<D> r = run(pr, o);
  for (std::size_t k = 0; k < 20; ++k) {
    const BasicTrialResult<D>& a = r.policy.trials[k];
    const BasicTrialResult<D>& b = r.replays[0].trials[k];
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
template <int D>
Paired paired(const BasicAgentSummary<D>& a, const BasicAgentSummary<D>& b) {
  Paired out;
  for (std::size_t k = 0; k < a.trials.size(); ++k) {
    const bool x = a.trials[k].outcome == TrialOutcome::kReached;
    const bool y = b.trials[k].outcome == TrialOutcome::kReached;
    out.first_only += x && !y;
    out.second_only += y && !x;
  }
  return out;
}

TYPED_TEST(SimulateDims, PolicyBeatsOpenLoopReplayThroughANarrowPassage) {
  constexpr int D = TypeParam::value;
  const Problem<D> pr = passage_problem<D>();
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    BasicSimulateOptions<D> o;
    o.trials = 200;
    o.seed = seed;
    o.kick_size = 1.5;
    o.kick_rate = 0.15;
    const BasicSimulationResult<D> r = run(pr, o);
    const BasicAgentSummary<D>& open_loop = r.replays[1];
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
  const Problem<2> plain = make_problem(corridor(), Vec2{2.5, 6.5}, Vec2{37.5, 6.5});
  const SimulationResult solid = run(plain, o);
  EXPECT_GT(solid.replays[0].outcome_counts[kCollision], 10);
  EXPECT_GT(solid.replays[1].outcome_counts[kCollision], 10);
  EXPECT_GT(solid.policy.outcome_counts[kCollision], 10);
  // Soft walls (Fig. 9): without a floor u = 0 inside the blocks and the policy agent is stuck
  // there; with one the field exists inside and it is never stuck.
  o.walls = WallRule::kSoft;
  const SimulationResult no_floor = run(plain, o);
  EXPECT_GT(no_floor.policy.outcome_counts[kStuck], 30);
  const Problem<2> floored = make_problem(corridor(), Vec2{2.5, 6.5}, Vec2{37.5, 6.5}, 1e-3);
  const SimulationResult soft = run(floored, o);
  EXPECT_EQ(soft.policy.outcome_counts[kStuck], 0);
  const Paired gain = paired(soft.policy, no_floor.policy);
  EXPECT_GT(gain.first_only - gain.second_only,
            3.0 * std::sqrt(gain.first_only + gain.second_only));
  // The open-loop replay carries on inside the block where a kick put it.
  EXPECT_GT(soft.replays[1].outcome_counts[kCollision], 10);
  EXPECT_GT(soft.policy.success_rate, soft.replays[1].success_rate);
}

template <int D>
ErrorCode error_of(const Problem<D>& pr, const BasicSimulateOptions<D>& o) {
  try {
    run(pr, o);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

TYPED_TEST(SimulateDims, BadInputsAreClearErrors) {
  constexpr int D = TypeParam::value;
  const Problem<D> pr =
      make_problem(open_grid<D>(10, 10, 10), testing::point<D>(1.5), testing::point<D>(8.5));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BasicSimulateOptions<D> o;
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
  const BasicDriftField<D> wrong(testing::cube<D>(3), Vec<D>{});
  o.drift = &wrong;
  EXPECT_EQ(error_of(pr, o), ErrorCode::kUsage);
  o = {};
  EXPECT_EQ(error_of(pr, o), ErrorCode::kInternal);  // no error: the options above were all
  try {
    const std::vector<BasicReplayPath<D>> empty{{"nothing", {}}};
    simulate(pr.p, pr.plan.potential, pr.start, pr.goal, pr.plan.path.points, empty, {});
    FAIL() << "an empty replay path was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
    EXPECT_NE(std::string(e.what()).find("nothing"), std::string::npos);
  }
}

TYPED_TEST(SimulateDims, ATailwindShortensTheTime) {
  // Drift 0.5 m/s along the straight path at 1 m/s own speed: time = length / 1.5 for every
  // agent (the policy agent stays on the axis by symmetry), to a step and the goal radius.
  constexpr int D = TypeParam::value;
  const Problem<D> pr =
      make_problem(open_grid<D>(40, 20, 13), at<D>(3.5, 10.5, 6.5), at<D>(36.5, 10.5, 6.5));
  const BasicDriftField<D> wind = uniform_drift(pr.p.geometry(), at<D>(0.5, 0.0, 0.0));
  BasicSimulateOptions<D> o;
  o.trials = 2;
  o.drift = &wind;
  const BasicSimulationResult<D> r = run(pr, o);
  const double expected = (pr.plan.metrics.length - 1.0) / 1.5;  // stops one cell short
  for (const BasicAgentSummary<D>* a : {&r.policy, &r.replays[0], &r.replays[1]}) {
    EXPECT_EQ(a->success_rate, 1.0) << a->name;
    EXPECT_NEAR(a->mean_time, expected, 0.5) << a->name;
  }
}

TEST(Simulate, KicksInAVolumePointOverTheSphere) {
  // A volume three voxels tall, the agents in its middle layer: kicks of 2 m leave it through
  // the top or the bottom unless they point within about 40 degrees of the horizontal (|z| <
  // 1.5 / 2 from the middle layer's centre), so with directions uniform over the sphere most
  // kicked trials end outside (54 of 89 when written). On a map of the same floor plan, with
  // the same seeds, the kicks stay in the plane, at least 15 m from every edge: only the odd
  // agent kicked behind the start, onto a streamline that swings wide, is lost (3).
  const Problem<3> pr = make_problem(testing::uniform_volume(41, 41, 3), Vec3{15.5, 20.5, 1.5},
                                     Vec3{25.5, 20.5, 1.5});
  VolumeSimulateOptions o;
  o.trials = 100;
  o.kick_size = 2.0;
  o.kick_rate = 0.2;
  const VolumeSimulationResult r = run(pr, o);
  const int left = r.policy.outcome_counts[static_cast<int>(TrialOutcome::kLeftMap)];
  int kicked = 0;
  for (const VolumeTrialResult& t : r.policy.trials) kicked += t.kicks > 0;
  // P(|z| > 0.75 for one kick) = 1 - 0.75 = 0.25 at least (more after drifting off centre).
  EXPECT_GT(left, kicked / 5);
  EXPECT_LT(left, kicked);
  const Problem<2> flat =
      make_problem(testing::uniform_map(41, 41), Vec2{15.5, 20.5}, Vec2{25.5, 20.5});
  SimulateOptions o2;
  o2.trials = 100;
  o2.kick_size = 2.0;
  o2.kick_rate = 0.2;
  EXPECT_LT(run(flat, o2).policy.outcome_counts[static_cast<int>(TrialOutcome::kLeftMap)],
            left / 5);
}

}  // namespace
}  // namespace ghpf
