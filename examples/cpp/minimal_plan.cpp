// SPDX-License-Identifier: Apache-2.0
// The smallest use of the ghpf library: plan on a map, print the path's scores.
//   minimal_plan                          a 40 x 24 m room with a wall and a gap, built here
//   minimal_plan MAP START_X START_Y GOAL_X GOAL_Y   any map ghpf reads (metres)
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "ghpf/error.hpp"
#include "ghpf/io/map_loader.hpp"
#include "ghpf/plan/planner.hpp"

namespace {

// P = 1 everywhere except a wall at x = 20..21 m that leaves a gap from y = 18 to 22 m.
ghpf::FitnessMap room_with_wall() {
  ghpf::GridGeometry g;
  g.nx = 40;
  g.ny = 24;
  g.resolution = 1.0;  // metres per cell
  ghpf::FitnessMap p(g, 1.0);
  for (int j = 0; j < g.ny; ++j) {
    if (j < 18 || j >= 22) p(20, j) = 0.0;
  }
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    ghpf::FitnessMap p;
    ghpf::Vec2 start{3.5, 3.5};
    ghpf::Vec2 goal{36.5, 3.5};
    if (argc == 6) {
      p = ghpf::io::load_map(argv[1]).fitness;
      start = {std::atof(argv[2]), std::atof(argv[3])};
      goal = {std::atof(argv[4]), std::atof(argv[5])};
    } else if (argc == 1) {
      p = room_with_wall();
    } else {
      std::fprintf(stderr, "usage: minimal_plan [MAP START_X START_Y GOAL_X GOAL_Y]\n");
      return 2;
    }
    const ghpf::PlanResult r = ghpf::plan(p, start, goal);
    std::printf("path %.2f m, risk %.2f m, %zu points, %d solver iterations, reached goal: %s\n",
                r.metrics.length, r.metrics.risk, r.path.points.size(),
                r.potential.report.iterations, r.path.reached_goal() ? "yes" : "no");
    return r.path.reached_goal() ? 0 : 1;
  } catch (const ghpf::Error& e) {
    std::fprintf(stderr, "minimal_plan: error: %s\n", e.what());
    return ghpf::exit_code(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "minimal_plan: error: %s\n", e.what());
    return 1;
  }
}
