// SPDX-License-Identifier: Apache-2.0
#include "ghpf/baselines/comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/fast_marching.hpp"
#include "ghpf/baselines/least_risk.hpp"
#include "ghpf/elapsed.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"

namespace ghpf::baselines {

namespace {

using ghpf::detail::seconds_since;

using Clock = std::chrono::steady_clock;

// A graph planner's cell path as a row: its own cost, the cells it expanded, and the world
// polyline scored by the one evaluator.
void record_grid_path(const FitnessMap& p, const GridPath& path, Vec2 start, Vec2 goal,
                      PlannerRun& r) {
  r.own_cost = path.cost;
  r.expanded = path.expanded;
  r.path = world_path(p.geometry(), path.cells, start, goal);
  r.metrics = evaluate_path(p, r.path);
}

bool is_reference(const std::string& planner) {
  return planner != "ghpf";
}

// Runs `body` into a PlannerRun, turning a planner's Error into a failed row; cancellation and
// bugs are not a planner's result and propagate.
PlannerRun attempt(const std::string& planner, const char* mode,
                   const std::function<void(PlannerRun&)>& body) {
  PlannerRun r;
  r.planner = planner;
  r.mode = mode;
  const auto t0 = Clock::now();
  try {
    body(r);
    r.ok = true;
  } catch (const Error& e) {
    if (e.code() == ErrorCode::kCancelled || e.code() == ErrorCode::kInternal) throw;
    r.ok = false;
    r.error = e.code();
    r.message = e.what();
    r.path.clear();
  }
  if (r.seconds == 0.0) r.seconds = seconds_since(t0);
  return r;
}

}  // namespace

const std::vector<std::string>& comparison_planners() {
  static const std::vector<std::string> kPlanners{"ghpf", "astar", "dstar_lite",
                                                  "fmm1", "fmm2",  "least_risk"};
  return kPlanners;
}

namespace {

const PlannerRun* best_reference(const std::vector<PlannerRun>& runs) {
  const PlannerRun* best = nullptr;
  for (const PlannerRun& r : runs) {
    if (!r.ok || !is_reference(r.planner) || !std::isfinite(r.metrics.risk)) continue;
    if (best == nullptr || r.metrics.risk < best->metrics.risk) best = &r;
  }
  return best;
}

}  // namespace

std::optional<double> reference_risk(const std::vector<PlannerRun>& runs) {
  const PlannerRun* best = best_reference(runs);
  return best ? std::optional(best->metrics.risk) : std::nullopt;
}

std::optional<double> reference_length(const std::vector<PlannerRun>& runs) {
  const PlannerRun* best = best_reference(runs);
  return best ? std::optional(best->metrics.length) : std::nullopt;
}

Comparison::Comparison(FitnessMap p, Vec2 start, Vec2 goal, PlanOptions ghpf_options,
                       SolveControl control)
    : p_(std::move(p)),
      start_(start),
      goal_(goal),
      options_(std::move(ghpf_options)),
      control_(std::move(control)) {
  validate_fitness(p_);
  start_cell_ = locate(p_.geometry(), start_, "start");
  goal_cell_ = locate(p_.geometry(), goal_, "goal");
  check_problem(p_, start_cell_, goal_cell_);
}

Comparison::~Comparison() = default;

PlannerRun Comparison::run_ghpf(const Field<double>* warm, const char* mode) {
  return attempt("ghpf", mode, [&](PlannerRun& r) {
    const auto t0 = Clock::now();
    const Potential v =
        solve_potential(p_, start_cell_, goal_cell_, options_.potential, control_, warm);
    const PolicyField policy(v);
    PathTracer tracer(v, policy, options_.trace);
    TracedPath path = trace_fan(p_, v, tracer, start_, goal_, options_.trace.fan, r.metrics);
    r.seconds = seconds_since(t0);
    if (!path.reached_goal()) throw Error(ErrorCode::kInternal, "ghpf: the traced path stopped");
    r.iterations = v.report.iterations;
    r.path = std::move(path.points);
    last_v_ = v.v;
  });
}

PlannerRun Comparison::run_dstar(const char* mode) {
  return attempt("dstar_lite", mode, [&](PlannerRun& r) {
    const auto t0 = Clock::now();
    if (!dstar_) dstar_ = std::make_unique<DStarLite>(p_, start_cell_, goal_cell_);
    const GridPath path = dstar_->plan();
    r.seconds = seconds_since(t0);
    record_grid_path(p_, path, start_, goal_, r);
    last_grid_path_ = path.cells;
  });
}

PlannerRun Comparison::run_astar() {
  return attempt("astar", "fresh", [&](PlannerRun& r) {
    const auto t0 = Clock::now();
    const GridPath path = astar(p_, start_cell_, goal_cell_);
    r.seconds = seconds_since(t0);
    record_grid_path(p_, path, start_, goal_, r);
    last_grid_path_ = path.cells;
  });
}

PlannerRun Comparison::run_least_risk() {
  return attempt("least_risk", "fresh", [&](PlannerRun& r) {
    const auto t0 = Clock::now();
    const GridPath path = least_risk(p_, start_cell_, goal_cell_);
    r.seconds = seconds_since(t0);
    record_grid_path(p_, path, start_, goal_, r);
  });
}

PlannerRun Comparison::run_fmm(int order) {
  return attempt(order == 1 ? "fmm1" : "fmm2", "fresh", [&](PlannerRun& r) {
    const auto t0 = Clock::now();
    FastMarchingPath path = fast_marching_path(p_, start_, goal_, order);
    r.seconds = seconds_since(t0);
    r.own_cost = path.travel_time;
    r.expanded = path.accepted;
    r.path = std::move(path.points);
    r.metrics = evaluate_path(p_, r.path);
  });
}

std::vector<PlannerRun> Comparison::run() {
  std::vector<PlannerRun> runs;
  runs.push_back(run_ghpf(nullptr, "fresh"));
  runs.push_back(run_astar());
  dstar_.reset();  // a fresh search on the current map
  runs.push_back(run_dstar("fresh"));
  for (const int order : {1, 2}) runs.push_back(run_fmm(order));
  runs.push_back(run_least_risk());
  return runs;
}

std::vector<CellChange> Comparison::obstruct(int side) {
  if (last_grid_path_.empty()) {
    throw Error(ErrorCode::kNoPath, "obstruct: there is no current path to block");
  }
  if (side < 1) throw Error(ErrorCode::kUsage, "obstruct: the block side must be at least 1 cell");
  const CellIndex centre = last_grid_path_[last_grid_path_.size() / 2];
  std::vector<CellChange> changes;
  for (int s = side;; s = std::max(1, s / 2)) {
    changes.clear();
    FitnessMap trial = p_;
    const int lo = -(s - 1) / 2;
    for (int dj = lo; dj < lo + s; ++dj) {
      for (int di = lo; di < lo + s; ++di) {
        const CellIndex c{centre.i + di, centre.j + dj};
        if (!passable(p_, c) || c == start_cell_ || c == goal_cell_) continue;
        changes.push_back({c, 0.0});
        trial[c] = 0.0;
      }
    }
    bool connected = true;
    try {
      astar(trial, start_cell_, goal_cell_);
    } catch (const Error& e) {
      if (e.code() != ErrorCode::kNoPath) throw;
      connected = false;
    }
    if (connected || s == 1) break;
  }
  for (const CellChange& c : changes) p_[c.cell] = c.fitness;
  if (dstar_) dstar_->update_cells(changes);
  return changes;
}

std::vector<PlannerRun> Comparison::rerun() {
  std::vector<PlannerRun> runs;
  const std::optional<Field<double>> warm = last_v_;
  runs.push_back(run_ghpf(warm ? &*warm : nullptr, "warm"));
  runs.push_back(run_ghpf(nullptr, "cold"));
  runs.push_back(run_astar());
  runs.push_back(dstar_ ? run_dstar("incremental") : run_dstar("fresh"));
  for (const int order : {1, 2}) runs.push_back(run_fmm(order));
  runs.push_back(run_least_risk());
  return runs;
}

}  // namespace ghpf::baselines
