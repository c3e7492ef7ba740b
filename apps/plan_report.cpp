// SPDX-License-Identifier: Apache-2.0
#include "plan_report.hpp"

#include <nlohmann/json.hpp>

#include "drift_plan.hpp"
#include "report_format.hpp"

namespace ghpf::cli {
namespace {

template <int D>
Json coordinates(const Vec<D>& p, Json into = Json::object()) {
  into["x"] = p.x;
  into["y"] = p.y;
  if constexpr (D == 3) into["z"] = p.z;
  return into;
}

template <int D>
Json cell_json(const Index<D>& c) {
  Json cell = Json::array();
  for (int axis = 0; axis < D; ++axis) cell.push_back(c[axis]);
  return cell;
}

template <int D>
Json endpoint_json(const BasicEndpoint<D>& e) {
  Json j = coordinates<D>(e.point);
  j["cell"] = cell_json<D>(e.cell);
  return j;
}

template <int D>
Json map_json(const PlanReport<D>& r) {
  const Geometry<D>& g = r.problem->map.fitness.geometry();
  Json j = {{"file", r.args->map}, {"kind", r.problem->map.kind}, {"nx", g.nx}, {"ny", g.ny}};
  if constexpr (D == 3) j["nz"] = g.nz;
  j["resolution"] = g.resolution;
  Json origin = Json::array();
  for (int axis = 0; axis < D; ++axis) origin.push_back(g.origin[axis]);
  j["origin"] = std::move(origin);
  return j;
}

/// The keys of one path: its measures (eq. 5) and how it was traced.
template <int D>
void path_keys(const BasicTracedPath<D>& path, const PathMetrics& m, Json& j, bool shape) {
  j["status"] = plan_status_name(plan_status(path));
  j["length_m"] = number(m.length);
  j["risk"] = number(m.risk);
  j["min_fitness"] = number(m.min_fitness);
  if (shape) {
    j["total_turning_rad"] = number(m.total_turning);
    j["max_curvature_per_m"] = number(m.max_curvature);
  }
  j["points"] = m.points;
  j["reached_goal"] = path.reached_goal();
  j["rk4_steps"] = path.rk4_steps;
  j["fallback_steps"] = path.fallback_steps;
}

template <int D>
Json start_json(const PlanOutcome<D>& r, const Geometry<D>& g, std::size_t k) {
  const PlanStart<D>& s = r.starts[k];
  Json j = {{"index", k}};
  j = coordinates<D>(s.point, std::move(j));
  j["cell"] = cell_json<D>(*g.cell_at(s.point));
  if (s.line > 0) j["line"] = s.line;
  path_keys(r.paths[k], r.metrics[k], j, /*shape=*/false);
  return j;
}

/// One path from --start or --scen, reported with the keys of the single-path summary.
template <int D>
bool single_path(const PlanReport<D>& r) {
  return r.args->starts_file.empty() && r.outcome->paths.size() == 1;
}

template <int D>
std::string paths_text(const PlanOutcome<D>& r) {
  if (r.paths.empty()) return "no start: the field and the policy only";
  if (r.paths.size() == 1) {
    const PathMetrics& m = r.metrics.front();
    return "path " + metres(m.length) + ", risk " + metres(m.risk) +
           format(", min P %.2f", m.min_fitness);
  }
  double length = 0.0;
  double risk = 0.0;
  std::size_t reached = 0;
  for (std::size_t k = 0; k < r.paths.size(); ++k) {
    length += r.metrics[k].length;
    risk += r.metrics[k].risk;
    reached += r.paths[k].reached_goal() ? 1 : 0;
  }
  const double n = static_cast<double>(r.paths.size());
  return format("%zu paths, %zu reached the goal, mean length ", r.paths.size(), reached) +
         metres(length / n) + ", mean risk " + metres(risk / n);
}

}  // namespace

template <int D>
std::string summary_line(const PlanReport<D>& r) {
  const PlanOutcome<D>& o = *r.outcome;
  const BasicPotential<D>& v = o.potential;
  const std::string& setting = r.args->setting;
  return "ghpf: " + (setting == "neumann" ? std::string() : setting + ", ") + paths_text(o) +
         format(", %d iterations (%s), residual %.1e, %zu %ss excluded", v.report.iterations,
                v.report.solver.c_str(), v.report.relative_residual, v.excluded_cells,
                kCellWord<D>) +
         format(", solve %.2f s, trace %.2f s, total %.2f s", o.times.solve, o.times.trace,
                r.total_seconds) +
         (r.drift != nullptr ? drift_summary(*r.drift) : std::string());
}

template <int D>
std::string summary_json(const PlanReport<D>& r) {
  const PlanOutcome<D>& o = *r.outcome;
  const BasicPotential<D>& v = o.potential;
  const Geometry<D>& g = r.problem->map.fitness.geometry();
  Json doc = {{"schema", "ghpf.plan_summary/1"},
              {"setting", r.args->setting},
              {"objective", r.args->objective}};
  if (single_path(r)) path_keys(o.paths.front(), o.metrics.front(), doc, /*shape=*/true);
  doc["solver"] = v.report.solver;
  doc["iterations"] = v.report.iterations;
  doc["relative_residual"] = number(v.report.relative_residual);
  doc["tolerance"] = r.drift != nullptr ? r.args->drift.tolerance : r.args->tolerance;
  doc["converged"] = v.report.converged;
  doc["threads"] = v.report.threads;
  doc["unknowns"] = v.unknowns;
  doc["excluded_cells"] = v.excluded_cells;
  doc["forbidden_cells"] = v.forbidden_cells;
  doc["times"] = {{"load_s", r.problem->load_seconds},
                  {"solve_s", o.times.solve},
                  {"trace_s", o.times.trace},
                  {"plan_s", o.times.total},
                  {"total_s", r.total_seconds}};
  doc["map"] = map_json(r);
  if (single_path(r)) doc["start"] = endpoint_json(r.problem->start);
  doc["goal"] = endpoint_json(r.problem->goal);
  if (o.many_starts) {
    Json starts = Json::array();
    for (std::size_t k = 0; k < o.paths.size(); ++k) starts.push_back(start_json(o, g, k));
    doc["starts"] = std::move(starts);
  }
  Json outputs = Json::object();
  for (const auto& [kind, file] : r.outputs) outputs[kind] = file;
  doc["outputs"] = std::move(outputs);
  if (r.problem->scenario) {
    doc["scenario"] = {{"index", r.problem->scenario->index},
                       {"optimal_length", r.problem->scenario->optimal_length}};
  }
  if (r.drift != nullptr) doc["drift"] = drift_json(*r.drift);
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

template std::string summary_line<2>(const PlanReport<2>&);
template std::string summary_line<3>(const PlanReport<3>&);
template std::string summary_json<2>(const PlanReport<2>&);
template std::string summary_json<3>(const PlanReport<3>&);

}  // namespace ghpf::cli
