// SPDX-License-Identifier: Apache-2.0
// `ghpf plan`: map + start + goal -> potential, policy, path, scores, files (docs/cli.md).
#pragma once

#include <stop_token>
#include <string>

#include <CLI/CLI.hpp>

#include "drift_plan.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

/// The options of `ghpf plan` as typed (map, problem and solver shared with `ghpf compare`);
/// empty strings are options not given.
struct PlanArgs : ProblemArgs, SolverArgs {
  std::string path_file;
  std::string frame_id = "map";
  std::string potential_file;
  std::string policy_file;
  std::string png_file;
  int png_size = 1024;
  bool no_arrows = false;
  int contours = 16;

  bool json = false;
  bool quiet = false;
  bool progress = false;

  DriftArgs drift;  ///< --drift and its companions (docs/drift.md)

  std::string setting = "neumann";  ///< --setting: an hpf_setting_name (docs/settings.md)
  std::string starts_file;          ///< --starts: many starts, one solve (plan_pipeline.hpp)
};

/// Registers `plan` on the top-level app; run() does the work once the command line is parsed.
class PlanCommand {
 public:
  explicit PlanCommand(CLI::App& app);

  bool selected() const { return command_->parsed(); }
  bool json() const { return args_.json; }

  /// Plans and writes the outputs; returns 0 or throws ghpf::Error (exit code = its code).
  int run(std::stop_token stop) const;

 private:
  void add_output_options();
  void add_setting_options();

  CLI::App* command_ = nullptr;
  PlanArgs args_;
};

}  // namespace ghpf::cli
