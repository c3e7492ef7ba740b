// SPDX-License-Identifier: Apache-2.0
// The drift target of issue 5: a drift solve (eq. 17) costs <= 10 linear solves (eq. 10) of the
// same map. Each benchmark iteration times both in the same process, back to back, and reports
// the ratio of the summed times (docs/drift.md has the results and the machine).
#include <benchmark/benchmark.h>

#include <chrono>

#include "ghpf/plan/drift_planner.hpp"

namespace ghpf::bench {
namespace {

enum class DriftCase { kVortex, kVortexObstruction, kRandom, kRandomObstacle };

FitnessMap box(int n, bool obstruction) {
  FitnessMap p(GridGeometry{n, n, 1.0, {0.0, 0.0}}, 1.0);
  if (!obstruction) return p;
  for (int j = 2 * n / 5; j < 3 * n / 5; ++j) {
    for (int i = 2 * n / 5; i < 3 * n / 5; ++i) p(i, j) = 0.0;
  }
  return p;
}

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void drift_vs_linear(benchmark::State& state, DriftCase which) {
  const int n = static_cast<int>(state.range(0));
  const bool obstruction =
      which == DriftCase::kVortexObstruction || which == DriftCase::kRandomObstacle;
  const FitnessMap p = box(n, obstruction);
  const bool vortex = which == DriftCase::kVortex || which == DriftCase::kVortexObstruction;
  const DriftField drift = vortex ? vortex_drift(p.geometry(), Rotation::kCounterClockwise)
                                  : random_drift(p.geometry(), 24, 0.0);
  const CellIndex start{n / 10, n / 10};
  const CellIndex goal{n - n / 10 - 1, n - n / 10 - 1};
  double linear_s = 0.0;
  double drift_s = 0.0;
  DriftReport report;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const Potential plain = solve_potential(p, start, goal);
    const auto t1 = std::chrono::steady_clock::now();
    const DriftPotential d = solve_drift_potential(p, start, goal, drift);
    const auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(plain.v.storage().data());
    benchmark::DoNotOptimize(d.potential.v.storage().data());
    linear_s += seconds(t1 - t0);
    drift_s += seconds(t2 - t1);
    report = d.report;
  }
  state.counters["linear_s"] = linear_s / static_cast<double>(state.iterations());
  state.counters["drift_s"] = drift_s / static_cast<double>(state.iterations());
  state.counters["cost_in_linear_solves"] = drift_s / linear_s;
  state.counters["outer_iterations"] = report.outer_iterations;
  state.counters["linear_solves"] = report.linear_solves;
  state.counters["residual"] = report.residual;
}

BENCHMARK_CAPTURE(drift_vs_linear, vortex, DriftCase::kVortex)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(drift_vs_linear, vortex_obstruction, DriftCase::kVortexObstruction)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(drift_vs_linear, random, DriftCase::kRandom)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(drift_vs_linear, random_obstacle, DriftCase::kRandomObstacle)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace ghpf::bench
