// SPDX-License-Identifier: Apache-2.0
// The problem of `ghpf plan` on a volume: the volume read, start and goal placed in voxels.
#include <chrono>
#include <optional>
#include <string>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/movingai3d.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {
namespace {

struct EndSpec {
  std::optional<Vec3> point;
  std::optional<VoxelIndex> voxel;
};

EndSpec parse_end(const std::string& point, const std::string& voxel, const char* name) {
  EndSpec spec;
  if (!point.empty()) spec.point = parse_point3(point, std::string("--") + name);
  if (!voxel.empty()) spec.voxel = parse_voxel(voxel, std::string("--") + name + "-cell");
  return spec;
}

void require_one(const EndSpec& spec, const char* name) {
  if (!spec.point && !spec.voxel) {
    throw Error(ErrorCode::kUsage, std::string("plan: give --") + name + " X,Y,Z or --" + name +
                                       "-cell I,J,K (or --scen FILE.3dscen) for a volume");
  }
}

io::VolumeLoadOptions load_options(const ProblemArgs& a) {
  io::VolumeLoadOptions options;
  options.format = io::volume_format(a.map_format);
  if (a.resolution > 0.0) options.resolution = a.resolution;
  if (!a.origin.empty()) options.origin = parse_point3(a.origin, "--origin");
  return options;
}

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

void place_from_scenario(const ProblemArgs& a, LoadedVolumeProblem& out) {
  const io::VolumeScenario scen = io::read_movingai_3dscen(a.scen);
  if (a.scen_index < 0 || static_cast<std::size_t>(a.scen_index) >= scen.entries.size()) {
    throw Error(ErrorCode::kUsage, "--scen-index " + std::to_string(a.scen_index) + ": '" + a.scen +
                                       "' has problems 0.." +
                                       std::to_string(static_cast<long>(scen.entries.size()) - 1));
  }
  const io::VolumeScenarioEntry& e = scen.entries[static_cast<std::size_t>(a.scen_index)];
  const VolumeGeometry& g = out.map.fitness.geometry();
  out.start = at_voxel(g, e.start, "start");
  out.goal = at_voxel(g, e.goal, "goal");
  out.scenario = ScenarioProblem{a.scen_index, e.optimal_length};
}

}  // namespace

void check_volume_problem_args(const ProblemArgs& a, bool start_optional) {
  const EndSpec start = parse_end(a.start, a.start_cell, "start");
  const EndSpec goal = parse_end(a.goal, a.goal_cell, "goal");
  if (a.scen.empty()) {
    if (!start_optional) require_one(start, "start");
    require_one(goal, "goal");
  }
  load_options(a);
}

LoadedVolumeProblem load_volume_problem(const ProblemArgs& a, bool start_optional) {
  const auto began = std::chrono::steady_clock::now();
  LoadedVolumeProblem out;
  out.map = io::load_volume(a.map, load_options(a));
  out.load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (out.map.kind == "movingai3d" && (a.resolution > 0.0 || !a.origin.empty())) {
    throw Error(ErrorCode::kUsage, std::string(a.resolution > 0.0 ? "--resolution" : "--origin") +
                                       " applies to .npy and VTK volumes; '" + a.map +
                                       "' (movingai3d) places itself");
  }
  const VolumeGeometry& g = out.map.fitness.geometry();
  if (!a.scen.empty()) {
    place_from_scenario(a, out);
  } else {
    const EndSpec start = parse_end(a.start, a.start_cell, "start");
    out.has_start = start.point || start.voxel || !start_optional;
    if (out.has_start) out.start = resolve(g, start, "start");
    out.goal = resolve(g, parse_end(a.goal, a.goal_cell, "goal"), "goal");
  }
  return out;
}

}  // namespace ghpf::cli
