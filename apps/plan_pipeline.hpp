// SPDX-License-Identifier: Apache-2.0
// `ghpf plan`, one pipeline for maps and volumes: check the command line, load the problem, solve,
// trace from every start, write the outputs, report (docs/cli.md).
#pragma once

#include <stop_token>
#include <string>
#include <vector>

#include "ghpf/plan/planner.hpp"
#include "plan_command.hpp"

namespace ghpf::cli {

/// A start to trace from, with the name its errors carry.
template <int D>
struct PlanStart {
  Vec<D> point{};
  std::string name;  ///< "start", or "--starts FILE line N: start"
  int line = 0;      ///< line of --starts, 0 for --start or --scen
};

/// What a plan produced, one path per start, whatever way it was solved.
template <int D>
struct PlanOutcome {
  BasicPotential<D> potential;
  std::vector<PlanStart<D>> starts;
  std::vector<BasicTracedPath<D>> paths;  ///< one per start, in the same order
  std::vector<PathMetrics> metrics;       ///< of each path (eq. 5)
  PlanTimes times;
  /// The many-start form of the report and the files: --starts, or a start-free setting, whose
  /// one solve serves any number of starts (docs/settings.md).
  bool many_starts = false;
};

/// Whether the command line asks for the many-start form (a start-free --setting, or --starts).
bool wants_many_starts(const PlanArgs& args);

/// Plans on the map (D = 2) or volume (D = 3) named by `args.map` and writes the outputs;
/// returns 0 or throws ghpf::Error (exit code = its code).
template <int D>
int run_plan(const PlanArgs& args, std::stop_token stop);

}  // namespace ghpf::cli
