// SPDX-License-Identifier: Apache-2.0
// What `ghpf plan` prints on stdout: one summary line, or one JSON object with --json.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/io/map_loader.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::cli {

struct DriftOutcome;

/// A start or goal as the user will want to see it: the world point and its cell.
struct Endpoint {
  Vec2 point{};  ///< metres
  CellIndex cell{};
};

/// Everything the report needs, gathered after the outputs are written.
struct PlanReport {
  std::string map_file;
  const io::LoadedMap* map = nullptr;
  const PlanResult* result = nullptr;
  Endpoint start;
  Endpoint goal;
  double tolerance = 0.0;  ///< the relative tolerance the solve was asked for
  double load_seconds = 0.0;
  double total_seconds = 0.0;  ///< the whole command: load, plan, render and write
  std::vector<std::pair<std::string, std::string>> outputs;  ///< (kind, file) actually written
  const DriftOutcome* drift = nullptr;  ///< with --drift: what the drift run adds
};

/// `ghpf: path 123.4 m, risk 140.2 m, min P 0.62, 57 iterations (mg), residual 8.1e-11, ...`
std::string summary_line(const PlanReport& report);

/// One JSON object on one line; the keys are listed in docs/cli.md. Non-finite numbers (the
/// risk of a path through P = 0) are written as null, since JSON has no inf.
std::string summary_json(const PlanReport& report);

}  // namespace ghpf::cli
