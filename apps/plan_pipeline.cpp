// SPDX-License-Identifier: Apache-2.0
#include "plan_pipeline.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <utility>

#include "drift_plan.hpp"
#include "ghpf/elapsed.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/hpf_setting.hpp"
#include "plan_outputs.hpp"
#include "plan_report.hpp"
#include "problem_options.hpp"
#include "progress.hpp"
#include "starts_file.hpp"

namespace ghpf::cli {
namespace {

using Clock = std::chrono::steady_clock;

using ghpf::detail::seconds_since;

bool has_start(const PlanArgs& a) {
  return !a.start.empty() || !a.start_cell.empty() || !a.scen.empty();
}

// ---- before any work: the command line on its own ----------------------------------------

/// What one solve can serve: the many-start form needs a start-free field, and drift plans
/// eq. (17) on the neumann setting only.
void check_many_starts(const PlanArgs& a) {
  // The risk objective is start-free in any case: one solve towards the goal serves them all.
  if (!a.starts_file.empty() && a.setting == "neumann" && a.objective != "risk") {
    throw Error(ErrorCode::kUsage,
                "--starts: the neumann setting's source is the start, so every start would need "
                "a solve of its own; choose --setting neumann-inflow, dirichlet or biharmonic");
  }
  if (a.drift.given()) {
    throw Error(ErrorCode::kUsage, "--drift plans eq. (17) on the neumann setting; --setting " +
                                       a.setting + " and --starts do not apply to it");
  }
  if (!a.path_file.empty() && a.starts_file.empty() && !has_start(a)) {
    throw Error(ErrorCode::kUsage, "--path: the " + a.setting +
                                       " setting traces a path only from a start; give --start "
                                       "X,Y, --start-cell I,J or --starts FILE");
  }
}

/// What the command line asks for, once it has been checked.
struct Request {
  PlanOptions options;
  io::DriftLoadOptions drift_load;
};

/// Every usage error before any work.
template <int D>
Request check_request(const PlanArgs& a) {
  const bool many = wants_many_starts(a);
  if (many) check_many_starts(a);
  if (a.drift.given() && a.fan != 0) {
    throw Error(ErrorCode::kUsage, "--fan: the drift planner traces the start's streamline");
  }
  if constexpr (D == 3) {
    if (a.no_arrows) {
      throw Error(ErrorCode::kUsage, "--no-arrows: pictures of volumes have no arrows");
    }
    if (a.drift.policy_arrows) {
      throw Error(ErrorCode::kUsage, "--policy-arrows: pictures of volumes have no arrows");
    }
    check_volume_problem_args(a, many);
  } else {
    check_problem_args(a, "plan", many);
  }
  // The library refuses what a grid cannot take (a volume: the biharmonic setting) with
  // kUsage; the solver options are checked here, before the map is read.
  PlanOptions options = plan_options(static_cast<const SolverArgs&>(a));
  const std::optional<HpfSetting> setting = parse_hpf_setting(a.setting);
  if (!setting) throw Error(ErrorCode::kUsage, "--setting: unknown '" + a.setting + "'");
  options.potential.setting = *setting;
  const io::DriftLoadOptions drift_load = check_drift_request<D>(a.drift);
  check_plan_outputs<D>(a);
  return {options, drift_load};
}

// ---- the problem ------------------------------------------------------------------------------

template <int D>
BasicLoadedProblem<D> load(const PlanArgs& a) {
  if constexpr (D == 2) {
    return load_problem(a, wants_many_starts(a));
  } else {
    return load_volume_problem(a, wants_many_starts(a));
  }
}

/// --start (or --scen) first, then every line of --starts; each outside the grid is refused
/// before the solve (forbidden and sealed cells need the solve).
template <int D>
std::vector<PlanStart<D>> starts_of(const PlanArgs& a, const std::vector<BasicStartLine<D>>& lines,
                                    const BasicLoadedProblem<D>& problem) {
  std::vector<PlanStart<D>> starts;
  if (problem.has_start) starts.push_back({problem.start.point, "start", 0});
  for (const BasicStartLine<D>& l : lines) {
    starts.push_back({l.point,
                      "--starts " + a.starts_file + " line " + std::to_string(l.line) + ": start",
                      l.line});
  }
  for (const PlanStart<D>& s : starts) {
    locate(problem.map.fitness.geometry(), s.point, s.name.c_str());
  }
  return starts;
}

// ---- the solve ------------------------------------------------------------------------------

template <int D>
void take(BasicPlanResult<D>&& r, PlanOutcome<D>& out) {
  out.potential = std::move(r.potential);
  out.paths.push_back(std::move(r.path));
  out.metrics.push_back(r.metrics);
  out.times = r.times;
}

template <int D>
void take(BasicMultiPlanResult<D>&& r, PlanOutcome<D>& out) {
  out.potential = std::move(r.potential);
  out.paths = std::move(r.paths);
  out.metrics = std::move(r.metrics);
  out.times = r.times;
}

/// One solve: the many-start form (plan_starts), drift (eq. 17, 2D), or plan().
template <int D>
PlanOutcome<D> solve(const PlanArgs& a, const Request& request,
                     const BasicLoadedProblem<D>& problem, std::vector<PlanStart<D>> starts,
                     const SolveControl& control, ProgressReporter& progress,
                     BasicDriftOutcome<D>& drift) {
  const PlanOptions& options = request.options;
  PlanOutcome<D> out;
  out.many_starts = wants_many_starts(a);
  const Fitness<D>& p = problem.map.fitness;
  const Vec<D>& goal = problem.goal.point;
  if (out.many_starts) {
    std::vector<Vec<D>> points;
    std::vector<std::string> names;
    for (const PlanStart<D>& s : starts) {
      points.push_back(s.point);
      names.push_back(s.name);
    }
    take(plan_starts<D>(p, points, goal, options, control, names), out);
  } else if (a.drift.given()) {
    take(plan_with_drift_args(a.drift, request.drift_load, p, problem.start.point, goal, options,
                              control, progress, drift),
         out);
  } else {
    take(plan(p, problem.start.point, goal, options, control), out);
  }
  out.starts = std::move(starts);
  progress.solved(out.potential.report);
  // The tracer guarantees arrival from any admissible start; failing that is a bug of ghpf.
  for (std::size_t k = 0; k < out.paths.size(); ++k) {
    if (!out.paths[k].reached_goal()) {
      throw Error(ErrorCode::kInternal,
                  out.starts[k].name + ": the traced path stopped before the goal (" +
                      std::to_string(out.paths[k].points.size()) + " points)");
    }
  }
  if (a.drift.given() && !drift.blind.path.reached_goal()) {
    throw Error(ErrorCode::kInternal, "the drift-blind path stopped before the goal");
  }
  return out;
}

}  // namespace

bool wants_many_starts(const PlanArgs& a) {
  return a.setting != "neumann" || !a.starts_file.empty();
}

template <int D>
int run_plan(const PlanArgs& a, std::stop_token stop) {
  const auto began = Clock::now();
  const Request request = check_request<D>(a);
  const std::vector<BasicStartLine<D>> lines =
      a.starts_file.empty() ? std::vector<BasicStartLine<D>>{} : read_starts<D>(a.starts_file);

  ProgressReporter progress = ProgressReporter::for_stderr(a.progress);
  progress.stage("load");
  const BasicLoadedProblem<D> problem = load<D>(a);
  std::vector<PlanStart<D>> starts = starts_of(a, lines, problem);

  progress.stage("solve");
  SolveControl control;
  control.progress = [&progress](int it, double residual) { progress.iteration(it, residual); };
  control.stop = std::move(stop);
  BasicDriftOutcome<D> drift;
  const PlanOutcome<D> outcome =
      solve(a, request, problem, std::move(starts), control, progress, drift);
  const BasicDriftOutcome<D>* drift_run = a.drift.given() ? &drift : nullptr;

  progress.stage("write");
  PlanReport<D> report;
  report.args = &a;
  report.problem = &problem;
  report.outcome = &outcome;
  report.drift = drift_run;
  report.outputs = write_plan_outputs(a, problem.map, outcome, problem.goal, drift_run);
  report.total_seconds = seconds_since(began);
  if (a.json) {
    std::cout << summary_json(report) << '\n';
  } else if (!a.quiet) {
    std::cout << summary_line(report) << '\n';
  }
  return 0;
}

template int run_plan<2>(const PlanArgs&, std::stop_token);
template int run_plan<3>(const PlanArgs&, std::stop_token);

}  // namespace ghpf::cli
