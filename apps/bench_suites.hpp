// SPDX-License-Identifier: Apache-2.0
// The suites of `ghpf bench`, each registered as a subcommand of `bench`.
#pragma once

#include <memory>

#include <CLI/CLI.hpp>

#include "bench_command.hpp"

namespace ghpf::cli {

/// `ghpf bench movingai MAP SCEN [--count N] [--blur SIGMA]`: 2D MovingAI problems.
std::unique_ptr<BenchSuite> make_movingai_suite(CLI::App& bench);

/// `ghpf bench movingai3d MAP.3dmap SCEN.3dscen [--count N] [--window M]`: 3D MovingAI problems,
/// GHPF only, scored against the scenario's optimal length.
std::unique_ptr<BenchSuite> make_movingai3d_suite(CLI::App& bench);

}  // namespace ghpf::cli
