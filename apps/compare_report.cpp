// SPDX-License-Identifier: Apache-2.0
#include "compare_report.hpp"
#include "report_format.hpp"

#include <cmath>
#include <cstdio>

#include "ghpf/io/path_io.hpp"

namespace ghpf::cli {
namespace {

std::string name_of(const baselines::PlannerRun& r) {
  return r.mode == "fresh" ? r.planner : r.planner + " (" + r.mode + ")";
}

}  // namespace

std::string table_text(const ComparisonTable& t) {
  const std::optional<double> optimum = baselines::reference_risk(t.runs);
  std::string out = t.title + "\n";
  out += format("%-24s %11s %11s %10s %7s %11s %12s %10s\n", "planner", "length m", "risk m",
                "risk/opt", "min P", "turning rad", "max curv 1/m", "time ms");
  for (const baselines::PlannerRun& r : t.runs) {
    if (!r.ok) {
      out += format("%-24s failed: %s\n", name_of(r).c_str(), r.message.c_str());
      continue;
    }
    const PathMetrics& m = r.metrics;
    const double ratio = optimum ? m.risk / *optimum : std::nan("");
    out += format("%-24s %11.2f %11.2f %10.4f %7.3f %11.3f %12.3f %10.3f\n", name_of(r).c_str(),
                  m.length, m.risk, ratio, m.min_fitness, m.total_turning, m.max_curvature,
                  1e3 * r.seconds);
  }
  if (optimum) {
    out += format("optimum (least risk of least_risk, A*, D* Lite, FMM): %.2f m\n", *optimum);
  } else {
    out += "optimum: none (no reference planner found a path)\n";
  }
  return out;
}

Json table_json(const ComparisonTable& t, const std::string& frame_id) {
  const std::optional<double> optimum = baselines::reference_risk(t.runs);
  const std::optional<double> optimum_length = baselines::reference_length(t.runs);
  Json planners = Json::array();
  for (const baselines::PlannerRun& r : t.runs) {
    Json row = {{"planner", r.planner}, {"mode", r.mode}, {"ok", r.ok}};
    if (!r.ok) {
      row["error"] = std::string(error_code_name(r.error));
      row["message"] = r.message;
      row["time_s"] = r.seconds;
      planners.push_back(std::move(row));
      continue;
    }
    const PathMetrics& m = r.metrics;
    row["length"] = number(m.length);
    row["risk"] = number(m.risk);
    row["risk_ratio"] = optimum ? number(m.risk / *optimum) : Json(nullptr);
    row["length_ratio"] = optimum_length ? number(m.length / *optimum_length) : Json(nullptr);
    row["min_fitness"] = number(m.min_fitness);
    row["total_turning"] = number(m.total_turning);
    row["max_curvature"] = number(m.max_curvature);
    row["time_s"] = r.seconds;
    row["own_cost"] = number(r.own_cost);
    row["expanded"] = r.expanded;
    row["iterations"] = r.iterations;
    row["poses"] = Json::parse(io::path_json(r.path, frame_id))["poses"];
    planners.push_back(std::move(row));
  }
  Json opt = optimum ? Json{{"risk", *optimum}, {"length", *optimum_length}} : Json(nullptr);
  return {{"title", t.title}, {"optimum", opt}, {"planners", std::move(planners)}};
}

}  // namespace ghpf::cli
