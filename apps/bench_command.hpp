// SPDX-License-Identifier: Apache-2.0
// `ghpf bench SUITE ...`: many problems, every planner, one evaluator; JSON Lines per
// (problem, planner) and a summary table (docs/cli.md, docs/benchmarks.md).
//
// A suite (MovingAI 2D against the baselines; MovingAI 3D against the scenario's optimum) is a
// subcommand of `bench` that turns its files into problems and each problem's planner runs into
// BenchRecords; writing, summing up and printing are shared here. To add one: implement BenchSuite
// in its own file, declare its factory in bench_suites.hpp and add it to the list in BenchCommand's
// constructor.
#pragma once

#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_records.hpp"
#include "bench_replan.hpp"
#include "file_guard.hpp"

namespace ghpf::cli {

/// Options every suite takes.
struct BenchCommonArgs {
  int count = 20;          ///< problems, spread evenly over the suite's problem file
  std::string jsonl_file;  ///< one JSON object per (problem, planner)
  bool json = false;       ///< the summary as JSON instead of the table
  bool progress = false;   ///< one line per problem on stderr
};
void add_bench_common_options(CLI::App& command, BenchCommonArgs& args);

/// One kind of benchmark run.
class BenchSuite {
 public:
  using Sink = std::function<void(std::vector<BenchRecord>)>;
  virtual ~BenchSuite() = default;
  virtual bool selected() const = 0;
  virtual const BenchCommonArgs& common() const = 0;
  /// Usage errors, before any work.
  virtual void check() const = 0;
  /// The files it reads (map, scenario), which --jsonl must not overwrite.
  virtual std::vector<NamedFile> inputs() const = 0;
  /// What the ratios of its records are taken against, for the summary's footnote.
  virtual std::string reference() const = 0;
  /// Plans the problems, handing each one's records to `sink` as it finishes.
  virtual void run(const Sink& sink, std::stop_token stop) const = 0;
};

class BenchCommand {
 public:
  explicit BenchCommand(CLI::App& app);
  ~BenchCommand();
  bool selected() const { return command_->parsed(); }
  int run(std::stop_token stop) const;

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::unique_ptr<BenchSuite>> suites_;
  // Not a problem suite: a sequence of changes to one problem (its own summary).
  std::unique_ptr<ReplanBench> replan_;
};

/// Indices of `count` problems spread evenly over 0 .. total - 1 (all if count >= total).
std::vector<std::size_t> spread_indices(std::size_t total, std::size_t count);

/// The problem loop of a suite: for each of the `common.count` problems spread_indices picks
/// out of `total`, stops on Ctrl-C (Error(kCancelled)), runs `body(k)`, and with --progress
/// prints a line for each problem `body` did not skip (it returns false for a zero-length one).
void for_each_problem(std::size_t total, const BenchCommonArgs& common, const std::stop_token& stop,
                      const std::function<bool(std::size_t)>& body);

}  // namespace ghpf::cli
