// SPDX-License-Identifier: Apache-2.0
// Solve time of eq. (10) per solver, map kind and size. Both solvers run in the same process on
// the same maps, so their ratio is measured, not assumed. Counters: iterations, the solver's
// relative residual, setup seconds, and nanoseconds per cell.
#include <benchmark/benchmark.h>

#include "bench_maps.hpp"
#include "ghpf/potential/potential.hpp"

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

// One benchmark per (solver, map kind); names read solve/<solver>_<kind>/<side>.
#define GHPF_SOLVE_BENCH(tag, solver, kind, ...)       \
  BENCHMARK_CAPTURE(solve, tag, solver, MapKind::kind) \
      ->ArgsProduct({{__VA_ARGS__}})                   \
      ->Unit(benchmark::kMillisecond)                  \
      ->UseRealTime()

GHPF_SOLVE_BENCH(mg_noise, "mg", kWhiteNoise, 256, 512, 1024);
GHPF_SOLVE_BENCH(cg_noise, "cg", kWhiteNoise, 256, 512, 1024);
GHPF_SOLVE_BENCH(mg_uniform, "mg", kUniform, 256, 1024);
GHPF_SOLVE_BENCH(mg_obstacles, "mg", kObstacles, 256, 1024);
GHPF_SOLVE_BENCH(cg_obstacles, "cg", kObstacles, 256);
GHPF_SOLVE_BENCH(mg_obstacles_floor, "mg", kObstaclesFloor, 256);

}  // namespace
}  // namespace ghpf::bench
