// SPDX-License-Identifier: Apache-2.0
// Whole plans (solve + policy + trace + scores) on real maps: the shipped demo map and the
// MovingAI maps in ../shared/data (skipped when absent).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "ghpf/io/map_loader.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::bench {
namespace {

void plan_on(benchmark::State& state, const std::filesystem::path& map, Vec2 start, Vec2 goal) {
  if (!std::filesystem::exists(map)) {
    state.SkipWithError(("missing " + map.string()).c_str());
    return;
  }
  const FitnessMap p = io::load_map(map).fitness;
  PlanResult r;
  for (auto _ : state) {
    r = plan(p, start, goal);
    benchmark::DoNotOptimize(r.path.points.data());
  }
  state.counters["cells"] = static_cast<double>(p.size());
  state.counters["iterations"] = r.potential.report.iterations;
  state.counters["solve_s"] = r.times.solve;
  state.counters["trace_s"] = r.times.trace;
  state.counters["fallback_steps"] = r.path.fallback_steps;
}

void plan_movingai(benchmark::State& state, const char* map, const char* scen) {
  const std::filesystem::path root = GHPF_SHARED_DATA_DIR "/movingai";
  if (!std::filesystem::exists(root / "scenarios" / scen)) {
    state.SkipWithError("no shared data");
    return;
  }
  const io::ScenarioEntry e = io::read_movingai_scen(root / "scenarios" / scen).back();
  const GridGeometry g{e.width, e.height, 1.0, {}};
  plan_on(state, root / "maps" / map, g.cell_center(io::scenario_start_cell(e)),
          g.cell_center(io::scenario_goal_cell(e)));
}

void demo(benchmark::State& s) {
  plan_on(s, GHPF_SOURCE_DIR "/maps/jacksboro/jacksboro.yaml", {4500, 23500}, {27700, 2600});
}
void maze512(benchmark::State& s) {
  plan_movingai(s, "mazes/maze512-1-0.map", "mazes/maze512-1-0.map.scen");
}
void random512(benchmark::State& s) {
  plan_movingai(s, "random/random512-10-0.map", "random/random512-10-0.map.scen");
}
void rooms512(benchmark::State& s) {
  plan_movingai(s, "rooms/8room_000.map", "rooms/8room_000.map.scen");
}

BENCHMARK(demo)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(maze512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(random512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(rooms512)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace ghpf::bench
