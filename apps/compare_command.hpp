// SPDX-License-Identifier: Apache-2.0
// `ghpf compare`: GHPF, A*, D* Lite and fast marching on one problem, one evaluator, one picture
// (docs/cli.md, docs/benchmarks.md).
#pragma once

#include <stop_token>
#include <string>

#include <CLI/CLI.hpp>

#include "problem_options.hpp"

namespace ghpf::cli {

struct CompareArgs : ProblemArgs, SolverArgs {
  std::string png_file;
  int png_size = 1024;
  bool obstruct = false;
  int obstruct_size = 0;  ///< cells; 0 = a sixteenth of the shorter map side, at least 3
  std::string frame_id = "map";
  bool json = false;
};

class CompareCommand {
 public:
  explicit CompareCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  /// Runs the planners and prints the table; returns 0 or throws ghpf::Error.
  int run(std::stop_token stop) const;

 private:
  CLI::App* command_ = nullptr;
  CompareArgs args_;
};

}  // namespace ghpf::cli
