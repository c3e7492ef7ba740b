// SPDX-License-Identifier: Apache-2.0
// ghpf_bench_movingai3d: plans problems of a MovingAI .3dscen on its .3dmap, on the whole volume
// or on a window around each problem, and prints one JSON line per problem and a last line with
// the peak memory. A harness rather than a Google Benchmark: one plan on the 89M-voxel Warframe
// map takes minutes, so each problem runs once (docs/solver.md, "Volumes").
//
//   ghpf_bench_movingai3d MAP.3dmap SCEN.3dscen [--count N] [--first K] [--window M]
//                         [--solver mg|cg] [--tol T]
//
// --count N problems, spread evenly over the file from --first K (default 0); --window M plans
// on the box around start and goal grown by M voxels on each side (clipped to the map) instead
// of the whole map. The scenario's optimal length is the 26-connected shortest path on the
// whole map; `length_ratio` is the GHPF path length over it. A window can cut off a detour the
// optimum takes, so only the whole map is the fair comparison; a window is a quick look.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/grid/window.hpp"
#include "ghpf/io/movingai3d.hpp"

namespace {

using ghpf::FitnessVolume;

struct Args {
  std::string map, scen, solver = "mg";
  int count = 1, first = 0, window = -1;
  double tol = 1e-10;
};

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> positional;
  for (int n = 1; n < argc; ++n) {
    const std::string s = argv[n];
    auto value = [&]() -> std::string {
      if (n + 1 >= argc) throw std::runtime_error(s + " needs a value");
      return argv[++n];
    };
    if (s == "--count")
      a.count = std::stoi(value());
    else if (s == "--first")
      a.first = std::stoi(value());
    else if (s == "--window")
      a.window = std::stoi(value());
    else if (s == "--solver")
      a.solver = value();
    else if (s == "--tol")
      a.tol = std::stod(value());
    else
      positional.push_back(s);
  }
  if (positional.size() != 2) throw std::runtime_error("usage: MAP.3dmap SCEN.3dscen [options]");
  a.map = positional[0];
  a.scen = positional[1];
  return a;
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;  // Linux reports KiB
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    const FitnessVolume map = ghpf::io::read_movingai_3dmap(a.map);
    const ghpf::io::VolumeScenario scen = ghpf::io::read_movingai_3dscen(a.scen);
    const int total = static_cast<int>(scen.entries.size());
    const int count = std::clamp(a.count, 1, total - a.first);
    ghpf::PlanOptions options;
    options.potential.solver = a.solver;
    options.potential.solver_params.rel_tol = a.tol;
    std::size_t largest = 0;
    for (int n = 0; n < count; ++n) {
      const int index = a.first + static_cast<int>((long(n) * (total - a.first)) / count);
      const auto& e = scen.entries[static_cast<std::size_t>(index)];
      const ghpf::VoxelPairPlan plan =
          ghpf::plan_voxel_pair(map, e.start, e.goal, a.window, options);
      const ghpf::VolumePlanResult& r = plan.result;
      largest = std::max(largest, plan.voxels);
      const nlohmann::ordered_json line = {
          {"index", index},
          {"voxels", plan.voxels},
          {"optimal_length", e.optimal_length},
          {"length", r.metrics.length},
          {"length_ratio", r.metrics.length / e.optimal_length},
          {"risk", r.metrics.risk},
          {"min_fitness", r.metrics.min_fitness},
          {"reached_goal", r.path.reached_goal()},
          {"fallback_steps", r.path.fallback_steps},
          {"iterations", r.potential.report.iterations},
          {"relative_residual", r.potential.report.relative_residual},
          {"solve_s", r.times.solve},
          {"trace_s", r.times.trace},
          {"plan_s", r.times.total},
      };
      std::cout << line.dump() << std::endl;
    }
    const double peak = peak_rss_bytes();
    const nlohmann::ordered_json summary = {
        {"peak_rss_bytes", peak},
        {"largest_volume_voxels", largest},
        {"bytes_per_voxel", peak / static_cast<double>(largest)},
        {"solver", a.solver},
    };
    std::cout << summary.dump() << std::endl;
    return 0;
  } catch (const ghpf::Error& e) {
    std::cerr << "ghpf_bench_movingai3d: error: " << e.what() << '\n';
    return ghpf::exit_code(e.code());
  } catch (const std::exception& e) {
    std::cerr << "ghpf_bench_movingai3d: error: " << e.what() << '\n';
    return 2;
  }
}
