// SPDX-License-Identifier: Apache-2.0
// GHPF and the baselines on one problem, every path scored by the one evaluator (metrics.hpp),
// and the replan after a block appears on the path (D* Lite incremental, GHPF warm-started).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ghpf/baselines/dstar_lite.hpp"
#include "ghpf/error.hpp"
#include "ghpf/grid/grid.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::baselines {

/// One planner's attempt at one problem.
struct PlannerRun {
  std::string planner;  ///< "ghpf", "astar", "dstar_lite", "fmm1", "fmm2", "least_risk"
  std::string mode;     ///< "fresh", or after a change "incremental" (D* Lite), "warm" (GHPF)
  bool ok = false;
  ErrorCode error = ErrorCode::kInternal;  ///< when !ok
  std::string message;                     ///< when !ok
  std::vector<Vec2> path;                  ///< world metres, start point to goal point
  PathMetrics metrics;                     ///< evaluate_path of `path` on the current map
  double seconds = 0.0;                    ///< the planner's own work, map already in memory
  double own_cost = 0.0;     ///< the planner's own idea of the cost: grid cost (A*, D* Lite), T at
                             ///< the start (FMM), 0 for GHPF, metres
  std::size_t expanded = 0;  ///< cells expanded (A*, D* Lite) or accepted (FMM)
  int iterations = 0;        ///< linear-solver iterations (GHPF)
};

/// The planners compare() runs, in table order.
const std::vector<std::string>& comparison_planners();

/// The least evaluated risk among the reference planners that succeeded (least_risk, A*, D* Lite,
/// FMM), the "optimum" of the risk / optimum column; nullopt if none did. least_risk (the exact
/// 16-connected optimum, least_risk.hpp) gives it almost everywhere; on binary maps FMM's
/// continuous geodesic can be a little shorter still (docs/benchmarks.md).
std::optional<double> reference_risk(const std::vector<PlannerRun>& runs);

/// The same for length: the length of the path that gave reference_risk.
std::optional<double> reference_length(const std::vector<PlannerRun>& runs);

/// Holds one problem and the planners' state across a change of the map.
class Comparison {
 public:
  /// Checks the problem (Error kInvalidMap / kInvalidProblem as the planners would).
  Comparison(FitnessMap p, Vec2 start, Vec2 goal, PlanOptions ghpf_options = {},
             SolveControl control = {});
  ~Comparison();

  /// Runs every planner of comparison_planners() on the current map. A planner that fails gets
  /// ok = false and its error; Error(kCancelled) propagates.
  std::vector<PlannerRun> run();

  /// Makes a square block of side up to `side` cells forbidden, centred on the middle cell of the
  /// current least-risk grid path, sparing the start and goal cells; halves the side while the
  /// block would cut every path (down to 1 cell; if even that does, keeps it). Returns the cells
  /// changed. Needs a run() before.
  std::vector<CellChange> obstruct(int side);

  /// After obstruct(): D* Lite repairs its search, GHPF re-solves from its last V (warm start),
  /// A* and FMM plan afresh; plus "ghpf" in mode "cold" (a re-solve from zero) for comparison.
  std::vector<PlannerRun> rerun();

  const FitnessMap& fitness() const { return p_; }

 private:
  PlannerRun run_ghpf(const Field<double>* warm, const char* mode);
  PlannerRun run_dstar(const char* mode);
  PlannerRun run_astar();
  PlannerRun run_fmm(int order);
  PlannerRun run_least_risk();

  FitnessMap p_;
  Vec2 start_, goal_;
  CellIndex start_cell_, goal_cell_;
  PlanOptions options_;
  SolveControl control_;
  std::unique_ptr<DStarLite> dstar_;
  std::optional<Field<double>> last_v_;
  std::vector<CellIndex> last_grid_path_;
};

}  // namespace ghpf::baselines
