// SPDX-License-Identifier: Apache-2.0
// `ghpf plan`: map + start + goal -> potential, policy, path, scores, files (docs/cli.md).
#pragma once

#include <stop_token>
#include <string>

#include <CLI/CLI.hpp>

#include "ghpf/io/map_loader.hpp"

namespace ghpf::cli {

/// The options of `ghpf plan` as typed; empty strings are options not given.
struct PlanArgs {
  std::string map;
  std::string map_format = "auto";  ///< auto, nav2, image, movingai, npy
  double resolution = 0.0;          ///< 0 = not given (the validator refuses 0 from the user)
  std::string origin;
  double unknown_fitness = 0.5;

  std::string start, start_cell, goal, goal_cell;
  std::string scen;
  int scen_index = 0;

  double floor = 0.0;
  std::string solver = "mg";
  double tolerance = 1e-10;
  int max_iterations = 0;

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
  void add_map_options();
  void add_problem_options();
  void add_solver_options();
  void add_output_options();

  CLI::App* command_ = nullptr;
  PlanArgs args_;
};

}  // namespace ghpf::cli
