// SPDX-License-Identifier: Apache-2.0
// The planner session (issue 20) against a fresh plan, in one process: a 19 x 19 (x 19) block
// of P changed near the middle of a graded map or volume, then replanned; and a new start in a
// goal-rooted field. Each benchmark alternates the block between two values so every iteration
// is a real change. Run: build/release/bench/ghpf_bench --benchmark_filter=Session
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true (docs/benchmarks.md,
// "Replanning").
#include <benchmark/benchmark.h>

#include <random>

#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/planner_session.hpp"

namespace ghpf::bench {
namespace {

// Graded P in [0.1, 1], a few walls, seeded: the same map in every run.
template <int D>
Fitness<D> graded(int n) {
  Geometry<D> g{};
  g.nx = g.ny = n;
  if constexpr (D == 3) g.nz = n;
  g.resolution = 1.0;
  Fitness<D> p(g, 1.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) v = u(rng) < 0.02 ? 0.0 : 0.1 + 0.9 * u(rng);
  return p;
}

template <int D>
Index<D> at(int value) {
  Index<D> c{};
  for (int axis = 0; axis < D; ++axis) c[axis] = value;
  return c;
}

template <int D>
PlanOptions options_of(int kind) {
  PlanOptions o;
  if (kind == 1) o.potential.setting = HpfSetting::kDirichlet;
  if (kind == 2) o.potential.objective = Objective::kRisk;
  return o;
}

// state.range(0): cells per side; range(1): 0 neumann, 1 dirichlet, 2 objective risk.
template <int D>
void session_block_replan(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Fitness<D> p = graded<D>(n);
  p[at<D>(2)] = p[at<D>(n - 3)] = 1.0;
  BasicPlanner<D> session(p, options_of<D>(static_cast<int>(state.range(1))));
  const Geometry<D> g = p.geometry();
  session.set_start(g.cell_center(at<D>(2)));
  session.set_goal(g.cell_center(at<D>(n - 3)));
  session.plan();
  const Index<D> lo = at<D>(n / 2 - 9);
  const Index<D> hi = at<D>(n / 2 + 9);
  int flip = 0;
  int iterations = 0;
  for (auto _ : state) {
    session.update_box(lo, hi, (++flip % 2) == 1 ? 0.15 : 0.9);
    benchmark::DoNotOptimize(session.plan().path.points.data());
    iterations += session.report().iterations;
  }
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

template <int D>
void fresh_block_plan(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Fitness<D> p = graded<D>(n);
  p[at<D>(2)] = p[at<D>(n - 3)] = 1.0;
  const PlanOptions o = options_of<D>(static_cast<int>(state.range(1)));
  const Geometry<D> g = p.geometry();
  int flip = 0;
  int iterations = 0;
  for (auto _ : state) {
    const double v = (++flip % 2) == 1 ? 0.15 : 0.9;
    // The session's block, set the same way.
    const int lo = n / 2 - 9;
    for (int k = lo; k < lo + (D == 3 ? 19 : 1); ++k) {
      for (int j = lo; j < lo + 19; ++j) {
        for (int i = lo; i < lo + 19; ++i) {
          Index<D> c{};
          c[0] = i;
          c[1] = j;
          if constexpr (D == 3) c[2] = k;
          p[c] = v;
        }
      }
    }
    const BasicPlanResult<D> r = plan(p, g.cell_center(at<D>(2)), g.cell_center(at<D>(n - 3)), o);
    benchmark::DoNotOptimize(r.path.points.data());
    iterations += r.potential.report.iterations;
  }
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

// A new start each iteration in a goal-rooted field: one trace.
template <int D>
void session_new_start(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Fitness<D> p = graded<D>(n);
  for (int k = 2; k < 8; ++k) p[at<D>(k)] = 1.0;
  p[at<D>(n - 3)] = 1.0;
  BasicPlanner<D> session(p, options_of<D>(static_cast<int>(state.range(1))));
  const Geometry<D> g = p.geometry();
  session.set_goal(g.cell_center(at<D>(n - 3)));
  session.set_start(g.cell_center(at<D>(2)));
  session.plan();
  int k = 0;
  for (auto _ : state) {
    session.set_start(g.cell_center(at<D>(2 + (++k % 6))));
    benchmark::DoNotOptimize(session.plan().path.points.data());
  }
}

BENCHMARK(session_block_replan<2>)
    ->ArgsProduct({{1000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(fresh_block_plan<2>)
    ->ArgsProduct({{1000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(session_new_start<2>)
    ->ArgsProduct({{1000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(session_block_replan<3>)
    ->ArgsProduct({{128}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(fresh_block_plan<3>)
    ->ArgsProduct({{128}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(session_new_start<3>)
    ->ArgsProduct({{128}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace ghpf::bench
