// SPDX-License-Identifier: Apache-2.0
// A planner session: the map, the options and the last field held between plans, so that a robot
// that replans at 1-10 Hz pays only for what changed (a new trace when only its start moved in a
// goal-rooted field; a warm-started solve after a map change or a new goal).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/solver/solver.hpp"

namespace ghpf {

/// What a session's plan() could keep from the plan before it.
enum class SessionReuse {
  kNothing,    ///< the first plan, or a field that cannot be warm-started: a cold solve
  kWarmStart,  ///< a new solve from the last V (the map, the goal, or a neumann start changed)
  kField,      ///< the last field as it was: only the path was traced again (a new start in a
               ///< goal-rooted field: the settings other than neumann, or objective risk)
  kResult,     ///< nothing changed since the last plan: its result, as it was
};
/// "nothing", "warm_start", "field", "result".
std::string_view session_reuse_name(SessionReuse reuse);

/// What the last plan() of a session did.
struct SessionReport {
  SessionReuse reuse = SessionReuse::kNothing;
  std::size_t changed_cells = 0;  ///< cells whose P changed since the plan before
  int iterations = 0;             ///< of the solve (0 when none ran)
  double setup_seconds = 0.0;     ///< the solver's setup (its hierarchy)
  double solve_seconds = 0.0;     ///< classify + assemble + setup + iterations
  double trace_seconds = 0.0;     ///< policy + path + scores
};

/// A planning session in D dimensions (Planner on a map, VolumePlanner in a volume), like
/// OMPL's SimpleSetup kept alive between queries. Every setter checks its input first and
/// changes nothing when it throws, so a session stays usable after any error:
///  - set_start / set_goal: Error(kInvalidProblem) for a point outside the grid or in a cell
///    whose conductivity is 0 (P = 0 with no floor);
///  - update_cells / update_box: kInvalidProblem for a cell outside the grid, kInvalidMap for a
///    P that is NaN, infinite, negative or > 1, kUsage for mismatched spans or an empty box.
/// plan() throws what ghpf::plan throws (kInvalidProblem when a map change made the start or
/// goal forbidden, kNoPath when it cut them apart, kNotConverged, kCancelled); the session keeps
/// its map, start and goal, and its last good result, and plans again once they are fixed.
///
/// The result equals a fresh ghpf::plan of the same map, start, goal and options: bit for bit
/// when the field is reused (kField, kResult) or solved cold, and to the solver's tolerance (the
/// path within a small fraction of a cell) after a warm start.
template <int D>
class BasicPlanner {
 public:
  /// Validates the map (kInvalidMap) and the options (kUsage) at once; plans nothing yet.
  explicit BasicPlanner(Fitness<D> p, PlanOptions options = {});
  ~BasicPlanner();
  BasicPlanner(BasicPlanner&&) noexcept;
  BasicPlanner& operator=(BasicPlanner&&) noexcept;

  void set_start(const Vec<D>& start);
  void set_goal(const Vec<D>& goal);
  /// Sets P at each cell to the value of the same position (both spans of one length).
  void update_cells(std::span<const std::type_identity_t<Index<D>>> cells,
                    std::span<const double> values);
  /// Sets P = value in every cell of the box lo..hi (inclusive, both inside the grid).
  void update_box(const Index<D>& lo, const Index<D>& hi, double value);

  /// Plans from the start to the goal (both must be set: kUsage otherwise), reusing what the
  /// changes since the last plan left valid. The reference stays valid until the next plan().
  const BasicPlanResult<D>& plan(const SolveControl& control = {});

  const Fitness<D>& map() const { return p_; }
  const PlanOptions& options() const { return options_; }
  const std::optional<Vec<D>>& start() const { return start_; }
  const std::optional<Vec<D>>& goal() const { return goal_; }
  /// The last successful plan's result; none before the first.
  const std::optional<BasicPlanResult<D>>& last_result() const { return result_; }
  /// What the last successful plan() reused and what it cost.
  const SessionReport& report() const { return report_; }

 private:
  // Whether the field depends on the start (neumann: the start is its source).
  bool field_needs_start() const;
  // The cell of a new start or goal, checked as plan() would check it.
  Index<D> checked_endpoint(const Vec<D>& point, const char* what) const;
  // The solve that the changes call for, warm-started from the last V where that is valid.
  BasicPotential<D> solve(const Vec<D>& start, const Vec<D>& goal, const SolveControl& control,
                          SessionReuse& reuse) const;
  // Lists a changed cell for the kept system (or drops it, past an eighth of the map).
  void note_change(std::size_t cell);
  // Whether plan() solves through the kept system (the harmonic neumann and dirichlet fields).
  bool keeps_system() const;
  // The kept system's solve: updates what the changed cells touched, solves from the last V and
  // writes the new field into result_ (in place, after everything that can throw). Returns
  // whether V and the roles came out the same bits as before (the policy, tracer and path stand).
  bool solve_kept(const Vec<D>& start, const Vec<D>& goal, const SolveControl& control,
                  SessionReport& rep);

  Fitness<D> p_;
  PlanOptions options_;
  std::optional<Vec<D>> start_;
  std::optional<Vec<D>> goal_;
  std::optional<BasicPlanResult<D>> result_;
  SessionReport report_;
  // The policy of the last field and a tracer on it (with its descent tree, once built): kept
  // while the field stands, so a new start costs one trace.
  std::unique_ptr<Policy<D>> policy_;
  std::unique_ptr<BasicPathTracer<D>> tracer_;
  // The conductivity, its faces, the assembled operator and the solver's vector of the last
  // plan (the harmonic neumann and dirichlet fields): a map change updates the cells it
  // touched instead of building them again. Dropped after an error or a change too large to
  // be worth it.
  struct Kept;
  std::unique_ptr<Kept> kept_;
  // Changes since the last successful plan; changed_ lists the cells (for kept_).
  std::vector<std::size_t> changed_;
  std::size_t changed_cells_ = 0;
  bool start_moved_ = true;
  bool goal_moved_ = true;
};
using Planner = BasicPlanner<2>;
using VolumePlanner = BasicPlanner<3>;

extern template class BasicPlanner<2>;
extern template class BasicPlanner<3>;

}  // namespace ghpf
