// SPDX-License-Identifier: Apache-2.0
// `ghpf bench replan --map MAP ...`: a seeded sequence of map, goal and start changes, each
// replanned by a planner session, planned fresh, and repaired by D* Lite, all in one process
// (docs/benchmarks.md "Replanning"; issue 20).
#pragma once

#include <memory>
#include <stop_token>

#include <CLI/CLI.hpp>

namespace ghpf::cli {

class ReplanBench {
 public:
  explicit ReplanBench(CLI::App& bench);
  ~ReplanBench();
  bool selected() const;
  int run(std::stop_token stop) const;

 private:
  struct Args;
  CLI::App* command_ = nullptr;
  std::unique_ptr<Args> args_;
};

}  // namespace ghpf::cli
