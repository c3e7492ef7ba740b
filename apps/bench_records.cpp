// SPDX-License-Identifier: Apache-2.0
#include "bench_records.hpp"
#include "report_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ghpf::cli {

std::vector<BenchRecord> records_of(const std::string& suite, const std::string& map,
                                    std::size_t problem,
                                    const std::vector<baselines::PlannerRun>& runs,
                                    const Json& extra) {
  const std::optional<double> risk0 = baselines::reference_risk(runs);
  const std::optional<double> length0 = baselines::reference_length(runs);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<BenchRecord> out;
  for (const baselines::PlannerRun& r : runs) {
    BenchRecord b;
    b.suite = suite;
    b.map = map;
    b.problem = problem;
    b.planner = r.mode == "fresh" ? r.planner : r.planner + "_" + r.mode;
    b.ok = r.ok && std::isfinite(r.metrics.risk);
    b.error = r.ok ? (b.ok ? "" : "infinite_risk") : std::string(error_code_name(r.error));
    b.length = r.metrics.length;
    b.risk = r.metrics.risk;
    b.risk_ratio = risk0 ? r.metrics.risk / *risk0 : nan;
    b.length_ratio = length0 ? r.metrics.length / *length0 : nan;
    b.total_turning = r.metrics.total_turning;
    b.max_curvature = r.metrics.max_curvature;
    b.min_fitness = r.metrics.min_fitness;
    b.time_s = r.seconds;
    b.extra = extra;
    out.push_back(std::move(b));
  }
  return out;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::vector<PlannerSummary> summarise(const std::vector<BenchRecord>& records) {
  std::vector<std::string> order;
  for (const BenchRecord& r : records) {
    if (std::find(order.begin(), order.end(), r.planner) == order.end()) order.push_back(r.planner);
  }
  std::vector<PlannerSummary> out;
  for (const std::string& planner : order) {
    PlannerSummary s;
    s.planner = planner;
    std::vector<double> risk, length, turning, time;
    for (const BenchRecord& r : records) {
      if (r.planner != planner) continue;
      ++s.problems;
      if (!r.ok) continue;
      ++s.successes;
      risk.push_back(r.risk_ratio);
      length.push_back(r.length_ratio);
      turning.push_back(r.total_turning);
      time.push_back(r.time_s);
      s.time_total += r.time_s;
    }
    s.risk_ratio_median = percentile(risk, 0.5);
    s.risk_ratio_p95 = percentile(risk, 0.95);
    s.length_ratio_median = percentile(length, 0.5);
    s.length_ratio_p95 = percentile(length, 0.95);
    s.turning_median = percentile(turning, 0.5);
    s.time_median = percentile(time, 0.5);
    out.push_back(std::move(s));
  }
  return out;
}

Json record_json(const BenchRecord& r) {
  Json j = {{"suite", r.suite},
            {"map", r.map},
            {"problem", r.problem},
            {"planner", r.planner},
            {"ok", r.ok}};
  if (!r.ok) j["error"] = r.error;
  j["length"] = number(r.length);
  j["risk"] = number(r.risk);
  j["risk_ratio"] = number(r.risk_ratio);
  j["length_ratio"] = number(r.length_ratio);
  j["total_turning"] = number(r.total_turning);
  j["max_curvature"] = number(r.max_curvature);
  j["min_fitness"] = number(r.min_fitness);
  j["time_s"] = number(r.time_s);
  for (const auto& [key, value] : r.extra.items()) j[key] = value;
  return j;
}

Json summary_json(const std::vector<PlannerSummary>& summary) {
  Json rows = Json::array();
  for (const PlannerSummary& s : summary) {
    rows.push_back({{"planner", s.planner},
                    {"problems", s.problems},
                    {"successes", s.successes},
                    {"success_rate", s.problems ? double(s.successes) / s.problems : 0.0},
                    {"risk_ratio_median", number(s.risk_ratio_median)},
                    {"risk_ratio_p95", number(s.risk_ratio_p95)},
                    {"length_ratio_median", number(s.length_ratio_median)},
                    {"length_ratio_p95", number(s.length_ratio_p95)},
                    {"total_turning_median", number(s.turning_median)},
                    {"time_s_median", number(s.time_median)},
                    {"time_s_total", number(s.time_total)}});
  }
  return rows;
}

std::string summary_table(const std::vector<PlannerSummary>& summary,
                          const std::string& reference) {
  std::string out =
      format("%-16s %9s %9s %9s %9s %9s %12s %10s %10s\n", "planner", "success", "risk/opt", "p95",
             "len/opt", "p95", "turning rad", "median ms", "total s");
  for (const PlannerSummary& s : summary) {
    out += format("%-16s %4zu/%-4zu %9.4f %9.4f %9.4f %9.4f %12.3f %10.3f %10.3f\n",
                  s.planner.c_str(), s.successes, s.problems, s.risk_ratio_median, s.risk_ratio_p95,
                  s.length_ratio_median, s.length_ratio_p95, s.turning_median, 1e3 * s.time_median,
                  s.time_total);
  }
  out += "risk/opt, len/opt: against " + reference +
         " on each problem (medians and 95th percentiles of the successes)\n";
  return out;
}

}  // namespace ghpf::cli
