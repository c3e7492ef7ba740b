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
#include "ghpf/io/movingai3d.hpp"
#include "ghpf/volume_planner.hpp"

namespace {

using ghpf::FitnessVolume;
using ghpf::VolumeGeometry;
using ghpf::VoxelIndex;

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

// The box around a and b grown by `margin`, clipped to the volume, as its own volume (same
// resolution, origin moved so world coordinates stay those of the whole map).
FitnessVolume window(const FitnessVolume& p, VoxelIndex a, VoxelIndex b, int margin,
                     VoxelIndex& lo) {
  const VolumeGeometry& g = p.geometry();
  VoxelIndex hi;
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = std::max(0, std::min(a[axis], b[axis]) - margin);
    hi[axis] = std::min(g.extent(axis) - 1, std::max(a[axis], b[axis]) + margin);
  }
  VolumeGeometry w = g;
  w.nx = hi.i - lo.i + 1;
  w.ny = hi.j - lo.j + 1;
  w.nz = hi.k - lo.k + 1;
  w.origin = g.grid_to_world({double(lo.i), double(lo.j), double(lo.k)});
  FitnessVolume out(w, 0.0);
  for (int k = 0; k < w.nz; ++k) {
    for (int j = 0; j < w.ny; ++j) {
      for (int i = 0; i < w.nx; ++i) out(i, j, k) = p(lo.i + i, lo.j + j, lo.k + k);
    }
  }
  return out;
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
      VoxelIndex lo{0, 0, 0};
      const FitnessVolume w = a.window >= 0 ? window(map, e.start, e.goal, a.window, lo) : map;
      const FitnessVolume& p = a.window >= 0 ? w : map;
      const VolumeGeometry& g = p.geometry();
      const VoxelIndex s{e.start.i - lo.i, e.start.j - lo.j, e.start.k - lo.k};
      const VoxelIndex t{e.goal.i - lo.i, e.goal.j - lo.j, e.goal.k - lo.k};
      largest = std::max(largest, p.size());
      const ghpf::VolumePlanResult r = ghpf::plan(p, g.voxel_center(s), g.voxel_center(t), options);
      const nlohmann::ordered_json line = {
          {"index", index},
          {"voxels", p.size()},
          {"optimal_length", e.optimal_length},
          {"length", r.metrics.length},
          {"length_ratio", r.metrics.length / e.optimal_length},
          {"risk", r.metrics.risk},
          {"min_fitness", r.metrics.min_fitness},
          {"reached_goal", r.path.reached_goal},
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
