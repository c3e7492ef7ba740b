// SPDX-License-Identifier: Apache-2.0
#include "plan_command.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "cli_values.hpp"
#include "file_guard.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "ghpf/solver/solver.hpp"
#include "plan_report.hpp"
#include "progress.hpp"
#include "setting_plan.hpp"
#include "volume_plan.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- before any work: the command line on its own ----------------------------------------

/// Every output file with the option that names it, sidecars included, so that two outputs
/// can never overwrite each other.
std::vector<NamedFile> planned_files(const PlanArgs& a) {
  std::vector<NamedFile> files;
  if (!a.path_file.empty()) files.push_back({"--path", a.path_file});
  if (!a.potential_file.empty()) {
    files.push_back({"--potential", a.potential_file});
    files.push_back({"--potential (sidecar)", io::sidecar_path(a.potential_file)});
  }
  if (!a.policy_file.empty()) {
    files.push_back({"--policy", a.policy_file});
    files.push_back({"--policy (sidecar)", io::sidecar_path(a.policy_file)});
  }
  if (!a.png_file.empty()) files.push_back({"--png", a.png_file});
  for (auto& file : drift_output_files(a.drift)) files.push_back(std::move(file));
  return files;
}

std::vector<NamedFile> planned_inputs(const PlanArgs& a) {
  std::vector<NamedFile> files = problem_input_files(a);
  if (!a.starts_file.empty()) files.push_back({"--starts", a.starts_file});
  for (auto& file : drift_input_files(a.drift)) files.push_back(std::move(file));
  return files;
}

}  // namespace

void check_plan_outputs(const PlanArgs& a) {
  if (!a.path_file.empty()) check_output_file(a.path_file, "--path", {".json", ".csv"});
  if (!a.potential_file.empty()) check_output_file(a.potential_file, "--potential", {".npy"});
  if (!a.policy_file.empty()) check_output_file(a.policy_file, "--policy", {".npy"});
  if (!a.png_file.empty()) check_output_file(a.png_file, "--png", {".png"});
  check_no_overwrite(planned_inputs(a), planned_files(a));
}

namespace {

// ---- the solve ------------------------------------------------------------------------------

void require_reached(const TracedPath& path) {
  // trace_path guarantees arrival from any admissible start; failing that is a bug of ghpf.
  if (!path.reached_goal()) {
    throw Error(ErrorCode::kInternal, "the traced path stopped before the goal (" +
                                          std::to_string(path.points.size()) + " points)");
  }
}

PlanResult solve(const PlanArgs& a, const io::DriftLoadOptions& drift_load, const FitnessMap& p,
                 const Endpoint& start, const Endpoint& goal, ProgressReporter& progress,
                 std::stop_token stop, DriftOutcome& drift) {
  SolveControl control;
  control.progress = [&progress](int it, double residual) { progress.iteration(it, residual); };
  control.stop = std::move(stop);
  const PlanOptions options = plan_options(static_cast<const SolverArgs&>(a));
  PlanResult result = a.drift.given()
                          ? plan_with_drift_args(a.drift, drift_load, p, start.point, goal.point,
                                                 options, control, progress, drift)
                          : plan(p, start.point, goal.point, options, control);
  progress.solved(result.potential.report);
  require_reached(result.path);
  if (a.drift.given()) require_reached(drift.blind.path);
  return result;
}

// ---- outputs: everything computed first, then each file written atomically ------------------

struct Products {
  std::optional<Field<Vec2>> policy;
  std::optional<render::RgbImage> picture;
};

Products make_products(const PlanArgs& a, const FitnessMap& p, const PlanResult& r,
                       const Endpoint& start, const Endpoint& goal, const DriftOutcome& drift) {
  Products out;
  const bool arrows = !a.png_file.empty() && !a.no_arrows;
  const bool drift_arrows = arrows && a.drift.given() && !a.drift.policy_arrows;
  if (!a.policy_file.empty() || (arrows && !drift_arrows)) {
    out.policy = PolicyField(r.potential).at_cell_centres();
  }
  if (a.png_file.empty()) return out;
  render::PlanScene scene;
  scene.fitness = &p;
  scene.potential = &r.potential;
  scene.policy = arrows && out.policy ? &*out.policy : nullptr;
  scene.drift = drift_arrows ? &drift.drift.field : nullptr;
  scene.paths.push_back(r.path.points);
  // The drift-blind path beside the drift-aware one (drawn second, thinner).
  if (a.drift.given()) scene.paths.push_back(drift.blind.path.points);
  scene.starts.push_back(start.point);
  scene.goals.push_back(goal.point);
  render::PictureOptions options;
  options.max_side_px = a.png_size;
  options.contour_count = a.contours;
  options.arrows = arrows;
  out.picture = render::draw_plan(scene, options);
  return out;
}

using Written = std::vector<std::pair<std::string, std::string>>;

void write_fields(const PlanArgs& a, const PlanResult& r, const Products& products,
                  Written& written) {
  const GridGeometry& g = r.potential.v.geometry();
  const auto ny = static_cast<std::size_t>(g.ny);
  const auto nx = static_cast<std::size_t>(g.nx);
  if (!a.potential_file.empty()) {
    io::write_npy(a.potential_file, r.potential.v.storage(), {ny, nx});
    io::write_grid_sidecar(a.potential_file, g, {ny, nx},
                           "potential V (dimensionless, V(start)=1, V(goal)=0)", "1");
    written.emplace_back("potential", a.potential_file);
    written.emplace_back("potential_sidecar", io::sidecar_path(a.potential_file).string());
  }
  if (!a.policy_file.empty()) {
    io::write_npy(a.policy_file, *products.policy);
    io::write_grid_sidecar(a.policy_file, g, {ny, nx, 2},
                           "policy u = -grad V at cell centres, [u_x, u_y]", "1/m");
    written.emplace_back("policy", a.policy_file);
    written.emplace_back("policy_sidecar", io::sidecar_path(a.policy_file).string());
  }
}

Written write_outputs(const PlanArgs& a, const PlanResult& r, const Products& products,
                      const DriftOutcome& drift) {
  Written written;
  if (a.drift.given()) write_drift_outputs(a.drift, drift, written);
  if (!a.path_file.empty()) {
    io::write_path(a.path_file, r.path.points, a.frame_id);
    written.emplace_back("path", a.path_file);
  }
  write_fields(a, r, products, written);
  if (products.picture) {
    io::write_png(a.png_file, *products.picture);
    written.emplace_back("png", a.png_file);
  }
  return written;
}

void print_report(const PlanArgs& a, const PlanReport& report) {
  if (a.json) {
    std::cout << summary_json(report) << '\n';
  } else if (!a.quiet) {
    std::cout << summary_line(report) << '\n';
  }
}

}  // namespace

// ---- the command line ---------------------------------------------------------------------

PlanCommand::PlanCommand(CLI::App& app) {
  command_ = app.add_subcommand("plan", "Plan a path on a map with the gamma-harmonic potential");
  command_->footer("Exit codes and output formats: docs/cli.md");
  add_map_options(*command_, args_, /*volumes=*/true);
  add_problem_options(*command_, args_);
  add_solver_options(*command_, args_);
  add_output_options();
  add_drift_options(*command_, args_.drift);
  add_setting_options();
}

void PlanCommand::add_setting_options() {
  command_
      ->add_option("--setting", args_.setting,
                   "HPF setting (Fig. 7): neumann (eq. 10, needs a start), neumann-inflow, "
                   "dirichlet, biharmonic (start-free: --start optional)")
      ->check(CLI::IsMember(hpf_setting_names()))
      ->capture_default_str()
      ->type_name("NAME");
  auto* starts =
      command_
          ->add_option("--starts", args_.starts_file,
                       "Many starts, one solve: a file of x,y lines in metres (start-free "
                       "settings)")
          ->type_name("FILE");
  for (const char* name : {"--start", "--start-cell", "--scen"}) starts->excludes(name);
}

void PlanCommand::add_output_options() {
  auto* path = command_->add_option("--path", args_.path_file, "Write the path (.json or .csv)")
                   ->type_name("OUT");
  command_->add_option("--frame-id", args_.frame_id, "header.frame_id of the path JSON")
      ->capture_default_str()
      ->needs(path);
  command_->add_option("--potential", args_.potential_file, "Write V as .npy + .npy.json")
      ->type_name("V.npy");
  command_->add_option("--policy", args_.policy_file, "Write u = -grad V as .npy + .npy.json")
      ->type_name("U.npy");
  auto* png = command_->add_option("--png", args_.png_file, "Write a picture of the plan")
                  ->type_name("PIC.png");
  command_->add_option("--png-size", args_.png_size, "Longest side of the picture, pixels")
      ->check(CLI::Range(16, 16384))
      ->capture_default_str()
      ->type_name("PX")
      ->needs(png);
  command_->add_flag("--no-arrows", args_.no_arrows, "No policy arrows in the picture")->needs(png);
  command_->add_option("--contours", args_.contours, "Iso-V lines in the picture; 0 = none")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str()
      ->type_name("N")
      ->needs(png);
  command_->add_flag("--json", args_.json, "Print the summary as one JSON object");
  command_->add_flag("--quiet", args_.quiet, "Print no summary line (errors still go to stderr)");
  command_->add_flag("--progress", args_.progress,
                     "Solver progress on stderr (a line on a terminal, else JSON lines)");
}

// ---- the run --------------------------------------------------------------------------------

int PlanCommand::run(std::stop_token stop) const {
  // Volumes (.3dmap, .vtk, a 3-D .npy) take the same options in three dimensions.
  if (io::is_volume_map(args_.map, args_.map_format)) {
    if (args_.drift.given()) {
      throw Error(ErrorCode::kUsage,
                  "--drift: drift-aware planning is for 2D maps; '" + args_.map + "' is a volume");
    }
    return run_volume_plan(args_, stop);
  }
  if (wants_setting_plan(args_)) return run_setting_plan(args_, stop);
  const auto began = Clock::now();
  check_problem_args(args_, "plan");  // every usage error before any work
  const io::DriftLoadOptions drift_load = check_drift_request(args_.drift);
  check_plan_outputs(args_);

  ProgressReporter progress = ProgressReporter::for_stderr(args_.progress);
  progress.stage("load");
  const LoadedProblem problem = load_problem(args_);
  const io::LoadedMap& map = problem.map;
  const Endpoint& start = problem.start;
  const Endpoint& goal = problem.goal;

  progress.stage("solve");
  DriftOutcome drift;
  const PlanResult result =
      solve(args_, drift_load, map.fitness, start, goal, progress, std::move(stop), drift);

  progress.stage("write");
  PlanReport report;
  report.outputs = write_outputs(
      args_, result, make_products(args_, map.fitness, result, start, goal, drift), drift);
  report.drift = args_.drift.given() ? &drift : nullptr;
  report.map_file = args_.map;
  report.map = &map;
  report.result = &result;
  report.start = start;
  report.goal = goal;
  report.tolerance = args_.drift.given() ? args_.drift.tolerance : args_.tolerance;
  report.load_seconds = problem.load_seconds;
  report.total_seconds = seconds_since(began);
  print_report(args_, report);
  return 0;
}

}  // namespace ghpf::cli
