// SPDX-License-Identifier: Apache-2.0
// Goal-seeking robustness (section II, property 4): an agent that follows the policy u = -grad V
// against agents that replay a fixed path, under the same random kicks and drift
// (docs/simulate.md).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/potential/drift_field.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"

namespace ghpf {

/// What a kick rate counts: kicks per metre the agent moves under its own command, or per second.
enum class KickRateUnit : std::uint8_t { kPerMetre, kPerSecond };

/// Whether a kick may throw the agent into a P = 0 cell without ending the trial.
enum class WallRule : std::uint8_t {
  kSolid,  ///< P = 0 cells are obstacles: being in one, by any cause, is a collision
  kSoft,   ///< P = 0 cells are regions to avoid (Fig. 9): a kick may land the agent inside, it
           ///< must then get out; driving into one from a P > 0 cell is still a collision
};

/// The options of simulate on a map (SimulateOptions) or in a volume (VolumeSimulateOptions).
template <int D>
struct BasicSimulateOptions {
  int trials = 100;
  std::uint64_t seed = 1;  ///< trial k draws its disturbances from (seed, k) only
  double speed = 1.0;      ///< the agent's own speed, m/s
  double dt = 0.0;         ///< control step, s; 0 = a quarter cell at `speed`
  /// metres: each kick moves the agent this far, direction uniform (on the circle; on the sphere
  /// in a volume)
  double kick_size = 0.0;
  double kick_rate = 0.0;  ///< mean kicks per unit of kick_rate_unit (a Poisson process)
  KickRateUnit kick_rate_unit = KickRateUnit::kPerMetre;
  WallRule walls = WallRule::kSolid;
  double time_limit = 0.0;   ///< s; 0 = 4 x the GHPF path length / speed + 10 s
  double goal_radius = 0.0;  ///< metres; 0 = one cell
  double lookahead = 0.0;    ///< metres, of the path trackers; 0 = two cells
  int recorded_trials = 0;   ///< trajectories kept for the first this many trials (pictures)
  /// m/s at cell centres on the map's (volume's) grid, added to every agent's own velocity; not
  /// owned.
  const BasicDriftField<D>* drift = nullptr;
};
using SimulateOptions = BasicSimulateOptions<2>;
using VolumeSimulateOptions = BasicSimulateOptions<3>;

/// How a trial ended.
enum class TrialOutcome : std::uint8_t {
  kReached,    ///< within goal_radius of the goal
  kCollision,  ///< in, or moved through, a P = 0 cell (see WallRule)
  kLeftMap,    ///< outside the map (the volume)
  kStuck,      ///< no command: the policy is 0 where the agent is (forbidden or excluded cell),
               ///< or an open-loop replay has run out of planned motion short of the goal
  kTimeOut,    ///< time_limit passed
};
const char* trial_outcome_name(TrialOutcome outcome) noexcept;  ///< "reached", "collision", ...

template <int D>
struct BasicTrialResult {
  TrialOutcome outcome = TrialOutcome::kTimeOut;
  double time = 0.0;            ///< s, at the end of the trial
  double travelled = 0.0;       ///< m moved under the agent's own command
  double mean_deviation = 0.0;  ///< m, mean over control steps of the distance to the nominal path
  double max_deviation = 0.0;   ///< m
  double risk = 0.0;  ///< integral of 1/P (user's map) along the motion, not across kicks; m
  int kicks = 0;
  std::vector<Vec<D>> trajectory;  ///< only for the first recorded_trials trials
};
using TrialResult = BasicTrialResult<2>;
using VolumeTrialResult = BasicTrialResult<3>;

/// One agent over all trials.
template <int D>
struct BasicAgentSummary {
  std::string name;             ///< "policy", or the replayed path's name
  std::vector<Vec<D>> nominal;  ///< the path deviations are measured from
  std::vector<BasicTrialResult<D>> trials;
  int successes = 0;
  double success_rate = 0.0;
  double mean_time = 0.0;       ///< s, over successful trials (0 if none)
  double mean_deviation = 0.0;  ///< m, mean over all trials of the per-trial mean
  double max_deviation = 0.0;   ///< m, over all trials
  double mean_risk = 0.0;       ///< m, over successful trials (inf if one crossed P = 0)
  int outcome_counts[5] = {0, 0, 0, 0, 0};  ///< indexed by TrialOutcome
};
using AgentSummary = BasicAgentSummary<2>;
using VolumeAgentSummary = BasicAgentSummary<3>;

/// How an agent replays a fixed path; neither ever replans.
enum class ReplayMode : std::uint8_t {
  kTrack,     ///< steers back to the path: pure pursuit of the point `lookahead` past its progress
  kOpenLoop,  ///< executes the path's remaining motion as planned, from wherever it is: a kick
              ///< or drift shifts the rest of the motion and is never undone
};

/// A fixed path to replay, world metres from the start to the goal.
template <int D>
struct BasicReplayPath {
  std::string name;  ///< e.g. "ghpf-track", "astar-open-loop"
  std::vector<Vec<D>> points;
  ReplayMode mode = ReplayMode::kTrack;
};
using ReplayPath = BasicReplayPath<2>;
using VolumeReplayPath = BasicReplayPath<3>;

template <int D>
struct BasicSimulationResult {
  BasicAgentSummary<D> policy;
  std::vector<BasicAgentSummary<D>> replays;  ///< in the order given
  double dt = 0.0;                            ///< s, as used
  double time_limit = 0.0;                    ///< s, as used
  double goal_radius = 0.0;                   ///< m, as used
  double lookahead = 0.0;                     ///< m, as used
};
using SimulationResult = BasicSimulationResult<2>;
using VolumeSimulationResult = BasicSimulationResult<3>;

/// Runs options.trials trials of each agent from `start` to `goal` (world metres). The policy
/// agent moves, each control step, speed * dt along the policy's streamline from where it is
/// (trace_path on `potential` with a look-ahead, so it never steers into a cell the field
/// forbids); each replay agent replays its fixed path without replanning, as its ReplayMode says
/// (tracking: nearest path point no more than a window ahead of the last one, then straight for
/// the point `lookahead` further on; open loop: the next speed * dt of the path's motion).
/// Then drift * dt is added, then the kicks due. `ghpf_path` is the nominal path of the policy
/// agent. Deterministic: the same inputs give the same result, and every agent of trial k meets
/// the same kicks (the k-th kick at the same time or distance travelled, in the same direction).
/// control.stop is polled between trials (Error kCancelled); control.progress is not used.
/// Errors: kUsage for options out of range (named), kInvalidProblem for a start that is not
/// admissible in `potential` or a replay path that is empty.
/// In a volume everything reads the same with voxels for cells: the policy agent follows the 3D
/// streamline, the kicks point uniformly over the sphere (the same marks as on a map, a second
/// draw per kick for its height), collisions and leaving are judged voxel by voxel, the drift
/// is trilinear.
template <int D>
BasicSimulationResult<D> simulate(const Fitness<D>& p, const BasicPotential<D>& potential,
                                  const std::type_identity_t<Vec<D>>& start,
                                  const std::type_identity_t<Vec<D>>& goal,
                                  std::span<const std::type_identity_t<Vec<D>>> ghpf_path,
                                  std::span<const std::type_identity_t<BasicReplayPath<D>>> replays,
                                  const std::type_identity_t<BasicSimulateOptions<D>>& options,
                                  const SolveControl& control = {});

}  // namespace ghpf
