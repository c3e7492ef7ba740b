// SPDX-License-Identifier: Apache-2.0
// What `ghpf compare` prints: one table per map state, or one JSON object with --json.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ghpf/baselines/comparison.hpp"

namespace ghpf::cli {

/// The planners' rows on one map state, with the optimum they are measured against.
struct ComparisonTable {
  std::string title;
  std::vector<baselines::PlannerRun> runs;
};

/// Fixed-width text: planner, length, risk, risk / optimum, min P, total turning, max
/// curvature, time; a failed planner shows its error instead. Ends with the optimum line.
std::string table_text(const ComparisonTable& table);

/// {"optimum": {...}, "planners": [{planner, mode, ok, length, risk, risk_ratio, min_fitness,
/// total_turning, max_curvature, time_s, own_cost, expanded, iterations, poses}, ...]}; poses
/// as `ghpf plan --path` writes them. Non-finite numbers are null.
nlohmann::ordered_json table_json(const ComparisonTable& table, const std::string& frame_id);

}  // namespace ghpf::cli
