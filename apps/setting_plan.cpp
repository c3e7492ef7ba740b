// SPDX-License-Identifier: Apache-2.0
#include "setting_plan.hpp"

#include <charconv>
#include <chrono>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "progress.hpp"
#include "report_format.hpp"
#include "starts_file.hpp"

namespace ghpf::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool has_start(const PlanArgs& a) {
  return !a.start.empty() || !a.start_cell.empty() || !a.scen.empty();
}

/// A start to trace from, with the name its errors carry.
struct Start {
  Vec2 point{};
  std::string name;  ///< "start", or "--starts FILE line N: start"
  int line = 0;      ///< line of --starts, 0 for --start
};

struct Traced {
  TracedPath path;
  PathMetrics metrics;
};

void check_request(const PlanArgs& a, HpfSetting setting) {
  // The risk objective is start-free in any case: one solve towards the goal serves them all.
  if (!a.starts_file.empty() && setting == HpfSetting::kNeumann && a.objective != "risk") {
    throw Error(ErrorCode::kUsage,
                "--starts: the neumann setting's source is the start, so every start would need "
                "a solve of its own; choose --setting neumann-inflow, dirichlet or biharmonic");
  }
  if (a.drift.given()) {
    throw Error(ErrorCode::kUsage, "--drift plans eq. (17) on the neumann setting; --setting " +
                                       a.setting + " and --starts do not apply to it");
  }
  if (!a.path_file.empty() && a.starts_file.empty() && !has_start(a)) {
    throw Error(ErrorCode::kUsage, "--path: the " + a.setting +
                                       " setting traces a path only from a start; give --start "
                                       "X,Y, --start-cell I,J or --starts FILE");
  }
}

std::vector<Start> starts_of(const PlanArgs& a, const std::vector<StartLine>& lines,
                             const LoadedProblem& problem) {
  std::vector<Start> starts;
  if (problem.has_start) starts.push_back({problem.start.point, "start", 0});
  for (const StartLine& l : lines) {
    starts.push_back({l.point,
                      "--starts " + a.starts_file + " line " + std::to_string(l.line) + ": start",
                      l.line});
  }
  // Outside the map is refused before the solve; forbidden and sealed cells need the solve.
  for (const Start& s : starts) locate(problem.map.fitness.geometry(), s.point, s.name.c_str());
  return starts;
}

// ---- outputs ------------------------------------------------------------------------------

// The shortest text that reads back to the same double, as in the single-path CSV.
std::string shortest(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// One entry of ghpf.paths/1 as text: its small keys, then the path's own JSON spliced in, so the
// document of many paths is never held as one JSON tree (a pose's tree is ~1 KB).
std::string path_entry(const Start& s, const Traced& t, std::size_t index,
                       const std::string& frame) {
  Json entry = {{"index", index}, {"start", {{"x", s.point.x}, {"y", s.point.y}}}};
  if (s.line > 0) entry["line"] = s.line;
  entry["reached_goal"] = t.path.reached_goal();
  std::string text = entry.dump();
  text.pop_back();  // the closing brace
  text += ",\"path\":";
  text += io::path_json(t.path.points, frame, -1);
  text += '}';
  return text;
}

void write_paths(const PlanArgs& a, const std::vector<Start>& starts,
                 const std::vector<Traced>& traced) {
  // One start from --start: the single-path files of the neumann setting.
  if (a.starts_file.empty()) {
    io::write_path(a.path_file, traced.front().path.points, a.frame_id);
    return;
  }
  // Streamed into the file one path at a time: memory grows with the points, not the starts.
  const bool csv = lower_extension(a.path_file) == ".csv";
  io::write_file_atomically(a.path_file, [&](std::ostream& out) {
    if (csv) {
      out << "path,x,y\n";
      for (std::size_t k = 0; k < traced.size(); ++k) {
        for (const Vec2& q : traced[k].path.points)
          out << k << ',' << shortest(q.x) << ',' << shortest(q.y) << '\n';
      }
      return;
    }
    const Json head = {{"schema", "ghpf.paths/1"}, {"header", {{"frame_id", a.frame_id}}}};
    std::string text = head.dump();
    text.pop_back();
    out << text << ",\"paths\":[";
    for (std::size_t k = 0; k < traced.size(); ++k) {
      out << (k ? ",\n" : "\n") << path_entry(starts[k], traced[k], k, a.frame_id);
    }
    out << "\n]}\n";
  });
}

using Written = std::vector<std::pair<std::string, std::string>>;

Written write_outputs(const PlanArgs& a, const FitnessMap& p, const Potential& pot,
                      const std::vector<Start>& starts, const std::vector<Traced>& traced,
                      Vec2 goal) {
  // Everything computed before the first file is written.
  const bool arrows = !a.png_file.empty() && !a.no_arrows;
  std::optional<Field<Vec2>> policy;
  if (!a.policy_file.empty() || arrows) policy = PolicyField(pot).at_cell_centres();
  std::optional<render::RgbImage> picture;
  if (!a.png_file.empty()) {
    render::PlanScene scene;
    scene.fitness = &p;
    scene.potential = &pot;
    scene.policy = arrows ? &*policy : nullptr;
    for (std::size_t k = 0; k < traced.size(); ++k) {
      scene.paths.push_back(traced[k].path.points);
      scene.starts.push_back(starts[k].point);
    }
    scene.goals.push_back(goal);
    render::PictureOptions options;
    options.max_side_px = a.png_size;
    options.contour_count = a.contours;
    options.arrows = arrows;
    picture = render::draw_plan(scene, options);
  }
  Written written;
  if (!a.path_file.empty()) {
    write_paths(a, starts, traced);
    written.emplace_back(a.starts_file.empty() ? "path" : "paths", a.path_file);
  }
  const GridGeometry& g = pot.v.geometry();
  const auto ny = static_cast<std::size_t>(g.ny);
  const auto nx = static_cast<std::size_t>(g.nx);
  if (!a.potential_file.empty()) {
    io::write_npy(a.potential_file, pot.v.storage(), {ny, nx});
    io::write_grid_sidecar(a.potential_file, g, {ny, nx},
                           "potential V of the " + a.setting +
                               " setting (dimensionless, V(goal)=0, 1 in forbidden cells)",
                           "1");
    written.emplace_back("potential", a.potential_file);
    written.emplace_back("potential_sidecar", io::sidecar_path(a.potential_file).string());
  }
  if (!a.policy_file.empty()) {
    io::write_npy(a.policy_file, *policy);
    io::write_grid_sidecar(a.policy_file, g, {ny, nx, 2},
                           "policy u = -grad V at cell centres, [u_x, u_y]", "1/m");
    written.emplace_back("policy", a.policy_file);
    written.emplace_back("policy_sidecar", io::sidecar_path(a.policy_file).string());
  }
  if (picture) {
    io::write_png(a.png_file, *picture);
    written.emplace_back("png", a.png_file);
  }
  return written;
}

// ---- the report -----------------------------------------------------------------------------

struct Report {
  const PlanArgs* args = nullptr;
  const LoadedProblem* problem = nullptr;
  const Potential* potential = nullptr;
  const std::vector<Start>* starts = nullptr;
  const std::vector<Traced>* traced = nullptr;
  Written outputs;
  double solve_seconds = 0.0;
  double trace_seconds = 0.0;
  double total_seconds = 0.0;
};

Json start_json(const Start& s, const Traced& t, const GridGeometry& g, std::size_t index) {
  const CellIndex c = *g.cell_at(s.point);
  Json j = {{"index", index}, {"x", s.point.x}, {"y", s.point.y}, {"cell", {c.i, c.j}}};
  if (s.line > 0) j["line"] = s.line;
  j["reached_goal"] = t.path.reached_goal();
  j["length_m"] = number(t.metrics.length);
  j["risk"] = number(t.metrics.risk);
  j["min_fitness"] = number(t.metrics.min_fitness);
  j["points"] = t.metrics.points;
  j["rk4_steps"] = t.path.rk4_steps;
  j["fallback_steps"] = t.path.fallback_steps;
  return j;
}

std::string summary_json(const Report& r) {
  const Potential& v = *r.potential;
  const GridGeometry& g = r.problem->map.fitness.geometry();
  const Endpoint& goal = r.problem->goal;
  Json doc = {{"schema", "ghpf.plan_summary/1"}, {"setting", r.args->setting}};
  // One start from --start: the same path keys as the neumann summary.
  if (r.args->starts_file.empty() && r.traced->size() == 1) {
    const Traced& t = r.traced->front();
    doc["length_m"] = number(t.metrics.length);
    doc["risk"] = number(t.metrics.risk);
    doc["min_fitness"] = number(t.metrics.min_fitness);
    doc["total_turning_rad"] = number(t.metrics.total_turning);
    doc["max_curvature_per_m"] = number(t.metrics.max_curvature);
    doc["points"] = t.metrics.points;
    doc["reached_goal"] = t.path.reached_goal();
    doc["rk4_steps"] = t.path.rk4_steps;
    doc["fallback_steps"] = t.path.fallback_steps;
  }
  doc["solver"] = v.report.solver;
  doc["iterations"] = v.report.iterations;
  doc["relative_residual"] = number(v.report.relative_residual);
  doc["tolerance"] = r.args->tolerance;
  doc["converged"] = v.report.converged;
  doc["threads"] = v.report.threads;
  doc["unknowns"] = v.unknowns;
  doc["excluded_cells"] = v.excluded_cells;
  doc["forbidden_cells"] = v.forbidden_cells;
  doc["times"] = {{"load_s", r.problem->load_seconds},
                  {"solve_s", r.solve_seconds},
                  {"trace_s", r.trace_seconds},
                  {"plan_s", r.solve_seconds + r.trace_seconds},
                  {"total_s", r.total_seconds}};
  doc["map"] = {
      {"file", r.args->map}, {"kind", r.problem->map.kind}, {"nx", g.nx},
      {"ny", g.ny},          {"resolution", g.resolution},  {"origin", {g.origin.x, g.origin.y}}};
  doc["goal"] = {{"x", goal.point.x}, {"y", goal.point.y}, {"cell", {goal.cell.i, goal.cell.j}}};
  if (r.args->starts_file.empty() && r.traced->size() == 1) {
    const Endpoint& s = r.problem->start;
    doc["start"] = {{"x", s.point.x}, {"y", s.point.y}, {"cell", {s.cell.i, s.cell.j}}};
  }
  Json starts = Json::array();
  for (std::size_t k = 0; k < r.traced->size(); ++k)
    starts.push_back(start_json((*r.starts)[k], (*r.traced)[k], g, k));
  doc["starts"] = std::move(starts);
  Json outputs = Json::object();
  for (const auto& [kind, file] : r.outputs) outputs[kind] = file;
  doc["outputs"] = std::move(outputs);
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string summary_line(const Report& r) {
  const Potential& v = *r.potential;
  std::string paths;
  const std::vector<Traced>& t = *r.traced;
  if (t.empty()) {
    paths = "no start: the field and the policy only";
  } else if (t.size() == 1) {
    paths = "path " + metres(t[0].metrics.length) + ", risk " + metres(t[0].metrics.risk) +
            format(", min P %.2f", t[0].metrics.min_fitness);
  } else {
    double length = 0.0;
    double risk = 0.0;
    std::size_t reached = 0;
    for (const Traced& x : t) {
      length += x.metrics.length;
      risk += x.metrics.risk;
      reached += x.path.reached_goal() ? 1 : 0;
    }
    const double n = static_cast<double>(t.size());
    paths = format("%zu paths, %zu reached the goal, mean length ", t.size(), reached) +
            metres(length / n) + ", mean risk " + metres(risk / n);
  }
  return "ghpf: " + r.args->setting + ", " + paths +
         format(", %d iterations (%s), residual %.1e, %zu cells excluded", v.report.iterations,
                v.report.solver.c_str(), v.report.relative_residual, v.excluded_cells) +
         format(", solve %.2f s, trace %.2f s, total %.2f s", r.solve_seconds, r.trace_seconds,
                r.total_seconds);
}

}  // namespace

bool wants_setting_plan(const PlanArgs& a) {
  return a.setting != "neumann" || !a.starts_file.empty();
}

int run_setting_plan(const PlanArgs& a, std::stop_token stop) {
  const auto began = Clock::now();
  const std::optional<HpfSetting> setting = parse_hpf_setting(a.setting);
  if (!setting) throw Error(ErrorCode::kUsage, "--setting: unknown '" + a.setting + "'");
  check_request(a, *setting);
  check_problem_args(a, "plan", /*start_optional=*/true);
  check_plan_outputs(a);
  const std::vector<StartLine> lines =
      a.starts_file.empty() ? std::vector<StartLine>{} : read_starts(a.starts_file);

  ProgressReporter progress = ProgressReporter::for_stderr(a.progress);
  progress.stage("load");
  const LoadedProblem problem = load_problem(a, /*start_optional=*/true);
  const FitnessMap& p = problem.map.fitness;
  const std::vector<Start> starts = starts_of(a, lines, problem);

  progress.stage("solve");
  SolveControl control;
  control.progress = [&progress](int it, double residual) { progress.iteration(it, residual); };
  control.stop = std::move(stop);
  PlanOptions options = plan_options(static_cast<const SolverArgs&>(a));
  options.potential.setting = *setting;
  const auto t0 = Clock::now();
  const Potential pot = solve_goal_potential(p, problem.goal.cell, options.potential, control);
  progress.solved(pot.report);
  const double solve_seconds = seconds_since(t0);

  progress.stage("trace");
  const auto t1 = Clock::now();
  for (const Start& s : starts) check_path_start(pot, s.point, s.name);
  const PolicyField policy(pot);
  PathTracer tracer(pot, policy, options.trace);
  std::vector<Traced> traced;
  for (const Start& s : starts) {
    Traced t{tracer.trace(s.point, problem.goal.point), {}};
    // The tracer guarantees arrival from any admissible start; failing that is a bug.
    if (!t.path.reached_goal()) {
      throw Error(ErrorCode::kInternal, s.name + ": the traced path stopped before the goal");
    }
    t.metrics = evaluate_path(p, t.path.points);
    traced.push_back(std::move(t));
  }
  const double trace_seconds = seconds_since(t1);

  progress.stage("write");
  Report report;
  report.args = &a;
  report.problem = &problem;
  report.potential = &pot;
  report.starts = &starts;
  report.traced = &traced;
  report.outputs = write_outputs(a, p, pot, starts, traced, problem.goal.point);
  report.solve_seconds = solve_seconds;
  report.trace_seconds = trace_seconds;
  report.total_seconds = seconds_since(began);
  if (a.json) {
    std::cout << summary_json(report) << '\n';
  } else if (!a.quiet) {
    std::cout << summary_line(report) << '\n';
  }
  return 0;
}

}  // namespace ghpf::cli
