// SPDX-License-Identifier: Apache-2.0
// `ghpf plan --setting neumann-inflow|dirichlet|biharmonic` and `--starts FILE`: one solve
// towards the goal, then a path from each start given (docs/settings.md, docs/cli.md).
#pragma once

#include <stop_token>

#include "plan_command.hpp"

namespace ghpf::cli {

/// Whether the command line asks for this run (a start-free --setting, or --starts).
bool wants_setting_plan(const PlanArgs& args);

/// Solves the setting of `args`, traces from --start or every line of --starts (or from no
/// start: the field and policy only), writes the outputs and prints the summary; returns 0 or
/// throws ghpf::Error.
int run_setting_plan(const PlanArgs& args, std::stop_token stop);

}  // namespace ghpf::cli
