// SPDX-License-Identifier: Apache-2.0
#include "volume_plan.hpp"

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
#include "ghpf/io/movingai3d.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/io/vtk.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/hpf_setting.hpp"
#include "ghpf/render/volume_picture.hpp"
#include "problem_options.hpp"
#include "progress.hpp"
#include "volume_plan_report.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct EndSpec {
  std::optional<Vec3> point;
  std::optional<VoxelIndex> voxel;
};

EndSpec parse_end(const std::string& point, const std::string& voxel, const char* name) {
  EndSpec spec;
  if (!point.empty()) spec.point = parse_point3(point, std::string("--") + name);
  if (!voxel.empty()) spec.voxel = parse_voxel(voxel, std::string("--") + name + "-cell");
  if (!spec.point && !spec.voxel) {
    throw Error(ErrorCode::kUsage, std::string("plan: give --") + name + " X,Y,Z or --" + name +
                                       "-cell I,J,K (or --scen FILE.3dscen) for a volume");
  }
  return spec;
}

// ---- before any work: options that make no sense for a volume, and the outputs ------------

void check_options(const PlanArgs& a) {
  if (a.no_arrows) {
    throw Error(ErrorCode::kUsage, "--no-arrows: pictures of volumes have no arrows");
  }
  if (!a.starts_file.empty()) {
    throw Error(ErrorCode::kUsage, "--starts: many starts read x,y lines for 2D maps; '" + a.map +
                                       "' is a volume (plan each start with --start X,Y,Z)");
  }
  // The library refuses what a volume cannot take (the biharmonic setting) with kUsage; the
  // other options are checked here, before the volume is read.
  (void)cli::plan_options(a);
}

// What the potential file says V is: the source and sink of eq. (10), or the goal alone.
std::string potential_meaning(const PlanArgs& a) {
  if (a.objective == "risk") return "risk potential v (metres of risk to the goal, v(goal)=0)";
  if (a.setting == "neumann") return "potential V (dimensionless, V(start)=1, V(goal)=0)";
  return "potential V of the " + a.setting +
         " setting (dimensionless, V(goal)=0, 1 in forbidden voxels)";
}

void check_outputs(const PlanArgs& a) {
  if (!a.path_file.empty()) check_output_file(a.path_file, "--path", {".json", ".csv"});
  if (!a.potential_file.empty()) {
    check_output_file(a.potential_file, "--potential", {".vtk", ".npy"});
  }
  if (!a.policy_file.empty()) check_output_file(a.policy_file, "--policy", {".vtk", ".npy"});
  if (!a.png_file.empty()) check_output_file(a.png_file, "--png", {".png"});
  std::vector<NamedFile> files;
  if (!a.path_file.empty()) files.push_back({"--path", a.path_file});
  for (const auto& [option, file] :
       {std::pair<std::string, std::string>{"--potential", a.potential_file},
        std::pair<std::string, std::string>{"--policy", a.policy_file}}) {
    if (file.empty()) continue;
    files.push_back({option, file});
    if (lower_extension(file) == ".npy") {
      files.push_back({option + " (sidecar)", io::sidecar_path(file)});
    }
  }
  if (!a.png_file.empty()) files.push_back({"--png", a.png_file});
  check_no_overwrite(problem_input_files(a), files);
}

io::VolumeLoadOptions load_options(const PlanArgs& a) {
  io::VolumeLoadOptions options;
  options.format = io::volume_format(a.map_format);
  if (a.resolution > 0.0) options.resolution = a.resolution;
  if (!a.origin.empty()) options.origin = parse_point3(a.origin, "--origin");
  return options;
}

// ---- start and goal on the loaded volume ------------------------------------------------------

VolumeEndpoint at_voxel(const VolumeGeometry& g, VoxelIndex c, const char* name) {
  if (!g.contains(c)) {
    throw Error(ErrorCode::kInvalidProblem,
                std::string(name) + " voxel (" + std::to_string(c.i) + ", " + std::to_string(c.j) +
                    ", " + std::to_string(c.k) + ") is outside the volume (" +
                    std::to_string(g.nx) + " x " + std::to_string(g.ny) + " x " +
                    std::to_string(g.nz) + " voxels)");
  }
  return {g.cell_center(c), c};
}

VolumeEndpoint resolve(const VolumeGeometry& g, const EndSpec& spec, const char* name) {
  if (spec.voxel) return at_voxel(g, *spec.voxel, name);
  return {*spec.point, locate(g, *spec.point, name)};
}

struct Ends {
  VolumeEndpoint start;
  VolumeEndpoint goal;
  std::optional<std::pair<int, double>> scenario;
};

Ends from_scenario(const PlanArgs& a, const VolumeGeometry& g) {
  const io::VolumeScenario scen = io::read_movingai_3dscen(a.scen);
  if (a.scen_index < 0 || static_cast<std::size_t>(a.scen_index) >= scen.entries.size()) {
    throw Error(ErrorCode::kUsage, "--scen-index " + std::to_string(a.scen_index) + ": '" + a.scen +
                                       "' has problems 0.." +
                                       std::to_string(static_cast<long>(scen.entries.size()) - 1));
  }
  const io::VolumeScenarioEntry& e = scen.entries[static_cast<std::size_t>(a.scen_index)];
  return {at_voxel(g, e.start, "start"), at_voxel(g, e.goal, "goal"),
          std::pair<int, double>{a.scen_index, e.optimal_length}};
}

// ---- outputs: computed, then each file written atomically -----------------------------------

using Written = std::vector<std::pair<std::string, std::string>>;

void write_potential(const PlanArgs& a, const VolumePotential& pot, Written& written) {
  const VolumeGeometry& g = pot.v.geometry();
  const auto shape =
      std::vector<std::size_t>{static_cast<std::size_t>(g.nz), static_cast<std::size_t>(g.ny),
                               static_cast<std::size_t>(g.nx)};
  if (lower_extension(a.potential_file) == ".npy") {
    io::write_npy(a.potential_file, pot.v.storage(), shape);
    io::write_volume_sidecar(a.potential_file, g, shape, potential_meaning(a),
                             a.objective == "risk" ? "m" : "1");
    written.emplace_back("potential", a.potential_file);
    written.emplace_back("potential_sidecar", io::sidecar_path(a.potential_file).string());
    return;
  }
  std::vector<io::VtkCellArray> arrays;
  arrays.push_back({"V", 1, [&](std::size_t n, double* out) { out[0] = pot.v.storage()[n]; }});
  arrays.push_back({"state", 1, [&](std::size_t n, double* out) {
                      out[0] = static_cast<double>(pot.state.storage()[n]);
                    }});
  io::write_vtk_volume(a.potential_file, g, arrays,
                       "ghpf potential V (V(start)=1, V(goal)=0); state 0 forbidden 1 excluded 2 "
                       "active 3 source 4 sink");
  written.emplace_back("potential", a.potential_file);
}

void write_policy(const PlanArgs& a, const VolumePotential& pot, Written& written) {
  const VolumePolicy policy(pot);
  const VolumeGeometry& g = pot.v.geometry();
  if (lower_extension(a.policy_file) == ".npy") {
    std::vector<double> data;
    data.reserve(3 * g.cell_count());
    for (std::size_t n = 0; n < g.cell_count(); ++n) {
      const Vec3 u = policy.at_cell_centre(g.cell_of_index(n));
      data.insert(data.end(), {u.x, u.y, u.z});
    }
    const std::vector<std::size_t> shape = {static_cast<std::size_t>(g.nz),
                                            static_cast<std::size_t>(g.ny),
                                            static_cast<std::size_t>(g.nx), 3};
    io::write_npy(a.policy_file, data, shape);
    io::write_volume_sidecar(a.policy_file, g, shape,
                             "policy u = -grad V at voxel centres, [u_x, u_y, u_z]", "1/m");
    written.emplace_back("policy", a.policy_file);
    written.emplace_back("policy_sidecar", io::sidecar_path(a.policy_file).string());
    return;
  }
  std::vector<io::VtkCellArray> arrays;
  arrays.push_back({"u", 3, [&](std::size_t n, double* out) {
                      const Vec3 u = policy.at_cell_centre(g.cell_of_index(n));
                      out[0] = u.x;
                      out[1] = u.y;
                      out[2] = u.z;
                    }});
  io::write_vtk_volume(a.policy_file, g, arrays, "ghpf policy u = -grad V at voxel centres, 1/m");
  written.emplace_back("policy", a.policy_file);
}

Written write_outputs(const PlanArgs& a, const io::LoadedVolume& map, const VolumePlanResult& r,
                      const Ends& ends) {
  // The picture is drawn before any file is written: a failure leaves nothing half done.
  std::optional<render::RgbImage> picture;
  if (!a.png_file.empty()) {
    render::VolumeScene scene;
    scene.fitness = &map.fitness;
    scene.potential = &r.potential;
    scene.path = r.path.points;
    scene.start = ends.start.point;
    scene.goal = ends.goal.point;
    render::PictureOptions options;
    options.max_side_px = a.png_size;
    options.contour_count = a.contours;
    picture = render::draw_volume_plan(scene, options);
  }
  Written written;
  if (!a.path_file.empty()) {
    io::write_path(a.path_file, r.path.points, a.frame_id);
    written.emplace_back("path", a.path_file);
  }
  if (!a.potential_file.empty()) write_potential(a, r.potential, written);
  if (!a.policy_file.empty()) write_policy(a, r.potential, written);
  if (picture) {
    io::write_png(a.png_file, *picture);
    written.emplace_back("png", a.png_file);
  }
  return written;
}

}  // namespace

int run_volume_plan(const PlanArgs& a, std::stop_token stop) {
  const auto began = Clock::now();
  // Every usage error before any work.
  check_options(a);
  std::optional<EndSpec> start_spec, goal_spec;
  if (a.scen.empty()) {
    start_spec = parse_end(a.start, a.start_cell, "start");
    goal_spec = parse_end(a.goal, a.goal_cell, "goal");
  }
  check_outputs(a);
  const io::VolumeLoadOptions options = load_options(a);

  ProgressReporter progress = ProgressReporter::for_stderr(a.progress);
  progress.stage("load");
  const auto load_began = Clock::now();
  const io::LoadedVolume map = io::load_volume(a.map, options);
  const double load_seconds = seconds_since(load_began);
  if (map.kind == "movingai3d" && (a.resolution > 0.0 || !a.origin.empty())) {
    throw Error(ErrorCode::kUsage, std::string(a.resolution > 0.0 ? "--resolution" : "--origin") +
                                       " applies to .npy and VTK volumes; '" + a.map +
                                       "' (movingai3d) places itself");
  }
  const VolumeGeometry& g = map.fitness.geometry();
  const Ends ends = a.scen.empty() ? Ends{resolve(g, *start_spec, "start"),
                                          resolve(g, *goal_spec, "goal"), std::nullopt}
                                   : from_scenario(a, g);

  progress.stage("solve");
  // The options of a 2D plan, the same in a volume (docs/conventions.md, "One pipeline").
  PlanOptions plan_request = cli::plan_options(a);
  plan_request.potential.setting = *parse_hpf_setting(a.setting);
  SolveControl control;
  control.progress = [&progress](int it, double residual) { progress.iteration(it, residual); };
  control.stop = std::move(stop);
  const VolumePlanResult result =
      plan(map.fitness, ends.start.point, ends.goal.point, plan_request, control);
  progress.solved(result.potential.report);
  if (!result.path.reached_goal()) {
    throw Error(ErrorCode::kInternal, "the traced path stopped before the goal");
  }

  progress.stage("write");
  VolumePlanReport report;
  report.outputs = write_outputs(a, map, result, ends);
  report.map_file = a.map;
  report.map = &map;
  report.result = &result;
  report.start = ends.start;
  report.goal = ends.goal;
  report.scenario = ends.scenario;
  report.setting = a.setting;
  report.objective = a.objective;
  report.tolerance = a.tolerance;
  report.load_seconds = load_seconds;
  report.total_seconds = seconds_since(began);
  if (a.json) {
    std::cout << summary_json(report) << '\n';
  } else if (!a.quiet) {
    std::cout << summary_line(report) << '\n';
  }
  return 0;
}

}  // namespace ghpf::cli
