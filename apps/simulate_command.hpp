// SPDX-License-Identifier: Apache-2.0
// `ghpf simulate`: the policy agent against agents that replay a fixed path, under the same
// random kicks and drift (docs/simulate.md).
#pragma once

#include <cstdint>
#include <stop_token>
#include <string>

#include <CLI/CLI.hpp>

#include "drift_plan.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

struct SimulateArgs : ProblemArgs, SolverArgs {
  int trials = 100;
  std::uint64_t seed = 1;
  double speed = 1.0;
  double dt = 0.0;
  double kick_size = 0.0;
  double kick_rate = 0.0;
  std::string kick_per = "metre";  ///< metre or second
  std::string walls = "solid";     ///< solid or soft
  double time_limit = 0.0;
  double goal_radius = 0.0;
  double lookahead = 0.0;
  std::string replay = "both";  ///< track, open-loop or both
  bool astar = false;
  DriftArgs drift;  ///< only spec, variables, time_index and region are offered
  std::string png_file;
  int png_size = 1024;
  int png_trials = 5;
  bool json = false;
};

class SimulateCommand {
 public:
  explicit SimulateCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  /// Plans once, runs the trials and prints the figures; returns 0 or throws ghpf::Error.
  int run(std::stop_token stop) const;

 private:
  CLI::App* command_ = nullptr;
  SimulateArgs args_;
};

}  // namespace ghpf::cli
