// SPDX-License-Identifier: Apache-2.0
// Solve time of eq. (10) per solver, map kind and size. Both solvers run in the same process on
// the same maps, so their ratio is measured, not assumed. Counters: iterations, the solver's
// relative residual, setup seconds, and nanoseconds per cell.
#include <benchmark/benchmark.h>

#include "bench_maps.hpp"
#include "ghpf/potential.hpp"

namespace ghpf::bench {
namespace {

void solve(benchmark::State& state, const char* solver, MapKind kind) {
  const int n = static_cast<int>(state.range(0));
  const FitnessMap p = generated_map(kind, n);
  PotentialOptions options;
  options.solver = solver;
  options.solver_params.max_iterations = 100000;
  SolveReport report;
  for (auto _ : state) {
    const Potential pot = solve_potential(p, bench_start(n), bench_goal(n), options);
    report = pot.report;
    benchmark::DoNotOptimize(pot.v.storage().data());
  }
  state.counters["iterations"] = report.iterations;
  state.counters["rel_residual"] = report.relative_residual;
  state.counters["setup_s"] = report.setup_seconds;
  state.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(n) * n, benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
  state.SetLabel(kind_name(kind));
}

void mg_noise(benchmark::State& s) {
  solve(s, "mg", MapKind::kWhiteNoise);
}
void cg_noise(benchmark::State& s) {
  solve(s, "cg", MapKind::kWhiteNoise);
}
void mg_uniform(benchmark::State& s) {
  solve(s, "mg", MapKind::kUniform);
}
void mg_obstacles(benchmark::State& s) {
  solve(s, "mg", MapKind::kObstacles);
}
void cg_obstacles(benchmark::State& s) {
  solve(s, "cg", MapKind::kObstacles);
}
void mg_obstacles_floor(benchmark::State& s) {
  solve(s, "mg", MapKind::kObstaclesFloor);
}

BENCHMARK(mg_noise)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(cg_noise)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(mg_uniform)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(mg_obstacles)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(cg_obstacles)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(mg_obstacles_floor)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace ghpf::bench
