// SPDX-License-Identifier: Apache-2.0
// The problem of `ghpf plan` on a volume: the volume read, start and goal placed in voxels.
#include <chrono>
#include <optional>
#include <string>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/movingai3d.hpp"
#include "problem_ends.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {
namespace {

io::VolumeLoadOptions load_options(const ProblemArgs& a) {
  io::VolumeLoadOptions options;
  options.format = io::volume_format(a.map_format);
  if (a.resolution > 0.0) options.resolution = a.resolution;
  if (!a.origin.empty()) options.origin = parse_point3(a.origin, "--origin");
  return options;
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
  out.start = at_cell<3>(g, e.start, "start");
  out.goal = at_cell<3>(g, e.goal, "goal");
  out.scenario = ScenarioProblem{a.scen_index, e.optimal_length};
}

}  // namespace

void check_volume_problem_args(const ProblemArgs& a, bool start_optional) {
  check_ends<3>(a, "plan", start_optional);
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
  if (!a.scen.empty()) {
    place_from_scenario(a, out);
  } else {
    place_ends(a, start_optional, out);
  }
  return out;
}

}  // namespace ghpf::cli
