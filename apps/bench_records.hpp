// SPDX-License-Identifier: Apache-2.0
// What `ghpf bench` records per (problem, planner) and how it sums them up. Independent of the
// suite and of the dimension: a 2D MovingAI run and a 3D one fill the same records.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ghpf/baselines/comparison.hpp"

namespace ghpf::cli {

/// One planner on one problem.
struct BenchRecord {
  std::string suite;        ///< "movingai", ...
  std::string map;          ///< map file
  std::size_t problem = 0;  ///< index in the suite's problem file
  std::string planner;
  bool ok = false;
  std::string error;  ///< error_code_name when !ok
  double length = 0.0;
  double risk = 0.0;
  double risk_ratio = 0.0;    ///< risk / least risk of the reference planners on this problem
  double length_ratio = 0.0;  ///< length / length of that least-risk path
  double total_turning = 0.0;
  double max_curvature = 0.0;
  double min_fitness = 0.0;
  double time_s = 0.0;
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();  ///< suite-specific fields
};

/// The records of one problem's planner runs (ratios against reference_risk / _length).
std::vector<BenchRecord> records_of(const std::string& suite, const std::string& map,
                                    std::size_t problem,
                                    const std::vector<baselines::PlannerRun>& runs,
                                    const nlohmann::ordered_json& extra);

/// Per planner, over all problems.
struct PlannerSummary {
  std::string planner;
  std::size_t problems = 0;
  std::size_t successes = 0;
  double risk_ratio_median = 0.0, risk_ratio_p95 = 0.0;
  double length_ratio_median = 0.0, length_ratio_p95 = 0.0;
  double turning_median = 0.0;
  double time_median = 0.0, time_total = 0.0;
};

/// Groups by planner in first-seen order. Ratios, turning and time over the successes only;
/// percentiles by nearest rank.
std::vector<PlannerSummary> summarise(const std::vector<BenchRecord>& records);

/// The nearest-rank percentile q in [0, 1] of `values` (sorted inside); NaN if empty.
double percentile(std::vector<double> values, double q);

nlohmann::ordered_json record_json(const BenchRecord& r);
nlohmann::ordered_json summary_json(const std::vector<PlannerSummary>& summary);
/// The table, with a footnote saying the ratios are "against `reference`".
std::string summary_table(const std::vector<PlannerSummary>& summary, const std::string& reference);

}  // namespace ghpf::cli
