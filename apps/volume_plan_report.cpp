// SPDX-License-Identifier: Apache-2.0
#include "volume_plan_report.hpp"
#include "report_format.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace ghpf::cli {
namespace {

Json endpoint_json(const VolumeEndpoint& e) {
  return {{"x", e.point.x},
          {"y", e.point.y},
          {"z", e.point.z},
          {"cell", {e.voxel.i, e.voxel.j, e.voxel.k}}};
}

}  // namespace

std::string summary_line(const VolumePlanReport& r) {
  const PathMetrics& m = r.result->metrics;
  const VolumePotential& v = r.result->potential;
  const PlanTimes& t = r.result->times;
  return "ghpf: path " + metres(m.length) + ", risk " + metres(m.risk) +
         format(", min P %.2f, %d iterations (%s), residual %.1e, %zu voxels excluded",
                m.min_fitness, v.report.iterations, v.report.solver.c_str(),
                v.report.relative_residual, v.excluded_cells) +
         format(", solve %.2f s, trace %.2f s, total %.2f s", t.solve, t.trace, r.total_seconds);
}

std::string summary_json(const VolumePlanReport& r) {
  const PathMetrics& m = r.result->metrics;
  const VolumePotential& v = r.result->potential;
  const VolumePath& path = r.result->path;
  const VolumeGeometry& g = r.map->fitness.geometry();
  const PlanTimes& t = r.result->times;
  Json outputs = Json::object();
  for (const auto& [kind, file] : r.outputs) outputs[kind] = file;
  Json doc = {
      {"schema", "ghpf.plan_summary/1"},
      {"setting", r.setting},
      {"objective", r.objective},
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
      {"times",
       {{"load_s", r.load_seconds},
        {"solve_s", t.solve},
        {"trace_s", t.trace},
        {"plan_s", t.total},
        {"total_s", r.total_seconds}}},
      {"map",
       {{"file", r.map_file},
        {"kind", r.map->kind},
        {"nx", g.nx},
        {"ny", g.ny},
        {"nz", g.nz},
        {"resolution", g.resolution},
        {"origin", {g.origin.x, g.origin.y, g.origin.z}}}},
      {"start", endpoint_json(r.start)},
      {"goal", endpoint_json(r.goal)},
      {"outputs", outputs},
  };
  if (r.scenario) {
    doc["scenario"] = {{"index", r.scenario->first}, {"optimal_length", r.scenario->second}};
  }
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace ghpf::cli
