// SPDX-License-Identifier: Apache-2.0
#include "plan_report.hpp"
#include "report_format.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "drift_plan.hpp"

namespace ghpf::cli {
namespace {

Json endpoint_json(const Endpoint& e) {
  return {{"x", e.point.x}, {"y", e.point.y}, {"cell", {e.cell.i, e.cell.j}}};
}

Json map_json(const PlanReport& r) {
  const GridGeometry& g = r.map->fitness.geometry();
  return {{"file", r.map_file}, {"kind", r.map->kind},        {"nx", g.nx},
          {"ny", g.ny},         {"resolution", g.resolution}, {"origin", {g.origin.x, g.origin.y}}};
}

Json times_json(const PlanReport& r) {
  const PlanTimes& t = r.result->times;
  return {{"load_s", r.load_seconds},
          {"solve_s", t.solve},
          {"trace_s", t.trace},
          {"plan_s", t.total},
          {"total_s", r.total_seconds}};
}

Json outputs_json(const PlanReport& r) {
  Json outputs = Json::object();
  for (const auto& [kind, file] : r.outputs) outputs[kind] = file;
  return outputs;
}

}  // namespace

std::string summary_line(const PlanReport& r) {
  const PathMetrics& m = r.result->metrics;
  const Potential& v = r.result->potential;
  const PlanTimes& t = r.result->times;
  return "ghpf: path " + metres(m.length) + ", risk " + metres(m.risk) +
         format(", min P %.2f, %d iterations (%s), residual %.1e, %zu cells excluded",
                m.min_fitness, v.report.iterations, v.report.solver.c_str(),
                v.report.relative_residual, v.excluded_cells) +
         format(", solve %.2f s, trace %.2f s, total %.2f s", t.solve, t.trace, r.total_seconds) +
         (r.drift != nullptr ? drift_summary(*r.drift) : std::string());
}

std::string summary_json(const PlanReport& r) {
  const PathMetrics& m = r.result->metrics;
  const Potential& v = r.result->potential;
  const TracedPath& path = r.result->path;
  Json doc = {
      {"schema", "ghpf.plan_summary/1"},
      {"setting", "neumann"},
      {"length_m", number(m.length)},
      {"risk", number(m.risk)},
      {"min_fitness", number(m.min_fitness)},
      {"total_turning_rad", number(m.total_turning)},
      {"max_curvature_per_m", number(m.max_curvature)},
      {"points", m.points},
      {"reached_goal", path.reached_goal()},
      {"rk4_steps", path.rk4_steps},
      {"fallback_steps", path.fallback_steps},
      {"solver", v.report.solver},
      {"iterations", v.report.iterations},
      {"relative_residual", number(v.report.relative_residual)},
      {"tolerance", r.tolerance},
      {"converged", v.report.converged},
      {"threads", v.report.threads},
      {"unknowns", v.unknowns},
      {"excluded_cells", v.excluded_cells},
      {"forbidden_cells", v.forbidden_cells},
      {"times", times_json(r)},
      {"map", map_json(r)},
      {"start", endpoint_json(r.start)},
      {"goal", endpoint_json(r.goal)},
      {"outputs", outputs_json(r)},
  };
  if (r.drift != nullptr) doc["drift"] = drift_json(*r.drift);
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace ghpf::cli
