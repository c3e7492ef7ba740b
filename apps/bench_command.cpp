// SPDX-License-Identifier: Apache-2.0
#include "bench_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bench_suites.hpp"
#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/atomic_file.hpp"

namespace ghpf::cli {

void add_bench_common_options(CLI::App& command, BenchCommonArgs& args) {
  command.add_option("--count", args.count, "Problems, spread evenly over the problem file")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str()
      ->type_name("N");
  command.add_option("--jsonl", args.jsonl_file, "Write one JSON line per problem and planner")
      ->type_name("OUT.jsonl");
  command.add_flag("--json", args.json, "Print the summary as JSON instead of a table");
  command.add_flag("--progress", args.progress, "One line per problem on stderr");
}

std::vector<std::size_t> spread_indices(std::size_t total, std::size_t count) {
  std::vector<std::size_t> out;
  if (total == 0 || count == 0) return out;
  if (count >= total) {
    for (std::size_t k = 0; k < total; ++k) out.push_back(k);
    return out;
  }
  if (count == 1) return {total - 1};
  for (std::size_t k = 0; k < count; ++k) {
    out.push_back(static_cast<std::size_t>(std::llround(
        static_cast<double>(k) * static_cast<double>(total - 1) / static_cast<double>(count - 1))));
  }
  return out;
}

void for_each_problem(std::size_t total, const BenchCommonArgs& common, const std::stop_token& stop,
                      const std::function<bool(std::size_t)>& body) {
  const std::vector<std::size_t> picked =
      spread_indices(total, static_cast<std::size_t>(common.count));
  std::size_t done = 0;
  for (const std::size_t k : picked) {
    if (stop.stop_requested()) throw Error(ErrorCode::kCancelled, "bench: interrupted");
    ++done;
    if (!body(k)) continue;
    if (common.progress) {
      std::fprintf(stderr, "{\"event\":\"problem\",\"done\":%zu,\"of\":%zu,\"index\":%zu}\n", done,
                   picked.size(), k);
    }
  }
}

BenchCommand::BenchCommand(CLI::App& app) {
  command_ = app.add_subcommand("bench", "Run every planner on many problems and sum up");
  command_->footer("Records, summary and exit codes: docs/cli.md; results: docs/benchmarks.md");
  command_->require_subcommand(1);
  suites_.push_back(make_movingai_suite(*command_));
  suites_.push_back(make_movingai3d_suite(*command_));
  replan_ = std::make_unique<ReplanBench>(*command_);
}

BenchCommand::~BenchCommand() = default;

int BenchCommand::run(std::stop_token stop) const {
  if (replan_->selected()) return replan_->run(std::move(stop));
  for (const auto& suite : suites_) {
    if (!suite->selected()) continue;
    const BenchCommonArgs& common = suite->common();
    if (!common.jsonl_file.empty()) {
      check_output_file(common.jsonl_file, "--jsonl", {".jsonl", ".ndjson"});
      check_no_overwrite(suite->inputs(), {{"--jsonl", common.jsonl_file}});
    }
    suite->check();
    std::vector<BenchRecord> records;
    suite->run(
        [&](std::vector<BenchRecord> batch) {
          for (BenchRecord& r : batch) records.push_back(std::move(r));
        },
        std::move(stop));
    const std::vector<PlannerSummary> summary = summarise(records);
    if (!common.jsonl_file.empty()) {
      io::write_file_atomically(common.jsonl_file, [&](std::ostream& out) {
        for (const BenchRecord& r : records) out << record_json(r).dump() << '\n';
      });
    }
    if (common.json) {
      nlohmann::ordered_json doc = {{"schema", "ghpf.bench_summary/1"},
                                    {"reference", suite->reference()},
                                    {"planners", summary_json(summary)}};
      if (!common.jsonl_file.empty()) doc["outputs"] = {{"jsonl", common.jsonl_file}};
      std::cout << doc.dump() << '\n';
    } else {
      std::cout << summary_table(summary, suite->reference());
    }
    return 0;
  }
  throw Error(ErrorCode::kUsage, "bench: give a suite (movingai, movingai3d, replan)");
}

}  // namespace ghpf::cli
