// SPDX-License-Identifier: Apache-2.0
// `ghpf`: the command-line front of the library. Dispatches to one subcommand and turns every
// failure into one stderr line and the exit code of docs/cli.md.
#include <cstring>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "cli_error.hpp"
#include "compare_command.hpp"
#include "ghpf/error.hpp"
#include "interrupt.hpp"
#include "map_tool.hpp"
#include "plan_command.hpp"
#include "simulate_command.hpp"

#ifndef GHPF_VERSION
#error "GHPF_VERSION must come from project(VERSION) in CMake"
#endif

namespace {

// The JSON error object is promised even when parsing fails, before CLI11 has set any flag.
bool wants_json(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--json") == 0) return true;
  }
  return false;
}

int run(int argc, char** argv) {
  // First, so that a Ctrl-C at any moment from here on is a clean exit 10.
  const ghpf::cli::InterruptStop interrupt;
  CLI::App app{"ghpf: motion planning with gamma-harmonic potential fields", "ghpf"};
  app.set_version_flag("--version", std::string("ghpf ") + GHPF_VERSION);
  app.require_subcommand(1);
  ghpf::cli::PlanCommand plan(app);
  ghpf::cli::MapCommand map(app);
  ghpf::cli::CompareCommand compare(app);
  ghpf::cli::BenchCommand bench(app);
  ghpf::cli::SimulateCommand simulate(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive as "errors" with exit code 0; CLI11 prints them to stdout.
    if (e.get_exit_code() == 0) return app.exit(e);
    return ghpf::cli::report_error(ghpf::ErrorCode::kUsage, e.what(), wants_json(argc, argv));
  }
  if (plan.selected()) return plan.run(interrupt.token());
  if (map.selected()) return map.run();
  if (compare.selected()) return compare.run(interrupt.token());
  if (bench.selected()) return bench.run(interrupt.token());
  if (simulate.selected()) return simulate.run(interrupt.token());
  return ghpf::cli::report_error(ghpf::ErrorCode::kInternal, "no subcommand ran", false);
}

}  // namespace

int main(int argc, char** argv) {
  const bool json = wants_json(argc, argv);
  using ghpf::ErrorCode;
  try {
    return run(argc, argv);
  } catch (const ghpf::Error& e) {
    return ghpf::cli::report_error(e.code(), e.what(), json);
  } catch (const std::bad_alloc&) {
    return ghpf::cli::report_error(ErrorCode::kTooLarge, "out of memory", json);
  } catch (const std::exception& e) {
    return ghpf::cli::report_error(ErrorCode::kInternal, std::string("internal error: ") + e.what(),
                                   json);
  } catch (...) {
    return ghpf::cli::report_error(ErrorCode::kInternal, "internal error: unknown exception", json);
  }
}
