// SPDX-License-Identifier: Apache-2.0
// `ghpf bench movingai3d MAP.3dmap SCEN.3dscen`: the problems of a MovingAI 3D scenario planned
// by GHPF on the whole volume or on a window around each problem, scored against the
// scenario's own optimal length (there are no 3D baselines to compare with).
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "bench_suites.hpp"
#include "ghpf/error.hpp"
#include "ghpf/grid/window.hpp"
#include "ghpf/io/movingai3d.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

namespace {

struct MovingAi3dArgs : SolverArgs {
  std::string map;
  std::string scen;
  int window = -1;  ///< margin in voxels around start and goal; -1 = the whole volume
  BenchCommonArgs common;
};

std::string voxel_text(VoxelIndex c) {
  return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ", " + std::to_string(c.k) + ")";
}

/// Every problem of the file must lie in the map: a scenario for another map is a usage
/// mistake of the whole run, found before the first (possibly minutes-long) solve.
void check_scenario_fits(const io::VolumeScenario& scen, const VolumeGeometry& g,
                         const std::string& scen_file, const std::string& map_file) {
  for (const io::VolumeScenarioEntry& e : scen.entries) {
    for (const auto& [what, c] : {std::pair{"start", e.start}, std::pair{"goal", e.goal}}) {
      if (g.contains(c)) continue;
      throw Error(ErrorCode::kInvalidProblem,
                  scen_file + ":" + std::to_string(e.line) + ": " + what + " voxel " +
                      voxel_text(c) + " is outside '" + map_file + "' (" + std::to_string(g.nx) +
                      " x " + std::to_string(g.ny) + " x " + std::to_string(g.nz) + " voxels)");
    }
  }
}

/// The record of one problem. Ratios are against the scenario's 26-connected optimal length;
/// on a binary map the risk of a path through free voxels is its length (eq. 5 with P = 1), so
/// risk / optimum is comparable with the 2D suite's column.
BenchRecord record_of(const std::string& map_file, std::size_t index,
                      const io::VolumeScenarioEntry& e, const VoxelPairPlan& plan) {
  const VolumePlanResult& r = plan.result;
  BenchRecord b;
  b.suite = "movingai3d";
  b.map = map_file;
  b.problem = index;
  b.planner = "ghpf";
  b.ok = r.path.reached_goal() && std::isfinite(r.metrics.risk);
  if (!b.ok) b.error = r.path.reached_goal() ? "infinite_risk" : "not_reached";
  b.length = r.metrics.length;
  b.risk = r.metrics.risk;
  b.risk_ratio = r.metrics.risk / e.optimal_length;
  b.length_ratio = r.metrics.length / e.optimal_length;
  b.total_turning = r.metrics.total_turning;
  b.max_curvature = r.metrics.max_curvature;
  b.min_fitness = r.metrics.min_fitness;
  b.time_s = r.times.total;
  b.extra = {{"reached_goal", r.path.reached_goal()},
             {"fallback_steps", r.path.fallback_steps},
             {"iterations", r.potential.report.iterations},
             {"relative_residual", r.potential.report.relative_residual},
             {"solve_s", r.times.solve},
             {"trace_s", r.times.trace},
             {"voxels", plan.voxels}};
  return b;
}

BenchRecord failure_of(const std::string& map_file, std::size_t index, const Error& error) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BenchRecord b;
  b.suite = "movingai3d";
  b.map = map_file;
  b.problem = index;
  b.planner = "ghpf";
  b.error = std::string(error_code_name(error.code()));
  b.length = b.risk = b.risk_ratio = b.length_ratio = nan;
  b.total_turning = b.max_curvature = b.min_fitness = nan;
  b.extra = {{"message", error.what()}};
  return b;
}

class MovingAi3dSuite final : public BenchSuite {
 public:
  explicit MovingAi3dSuite(CLI::App& bench) {
    command_ = bench.add_subcommand("movingai3d", "MovingAI .3dmap with its .3dscen problems");
    command_->add_option("map", args_.map, "MovingAI .3dmap file")->required()->type_name("MAP");
    command_->add_option("scen", args_.scen, "Its .3dscen file")->required()->type_name("SCEN");
    command_
        ->add_option("--window", args_.window,
                     "Plan on the box around start and goal grown by M voxels (default: the "
                     "whole map)")
        ->check(CLI::Range(0, 1000000))
        ->type_name("M");
    add_solver_options(*command_, args_);
    add_bench_common_options(*command_, args_.common);
  }

  bool selected() const override { return command_->parsed(); }
  const BenchCommonArgs& common() const override { return args_.common; }
  std::vector<NamedFile> inputs() const override {
    return {{"MAP", args_.map}, {"SCEN", args_.scen}};
  }
  void check() const override {
    (void)plan_options(args_);  // --gamma, --objective, --epsilon: the usage errors, once
  }
  std::string reference() const override {
    return "the scenario's 26-connected optimal length (a grid path, up to 13 % above the "
           "straight line)";
  }

  void run(const Sink& sink, std::stop_token stop) const override {
    const FitnessVolume p = io::read_movingai_3dmap(args_.map);
    const io::VolumeScenario scen = io::read_movingai_3dscen(args_.scen);
    check_scenario_fits(scen, p.geometry(), args_.scen, args_.map);
    SolveControl control;
    control.stop = stop;
    // The window's margin, or null for the whole volume.
    const nlohmann::ordered_json window =
        args_.window < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args_.window);
    for_each_problem(scen.entries.size(), args_.common, stop, [&](std::size_t k) {
      const io::VolumeScenarioEntry& e = scen.entries[k];
      if (e.start == e.goal) return false;  // a zero-length problem: nothing to compare
      BenchRecord record;
      try {
        record = record_of(
            args_.map, k, e,
            plan_voxel_pair(p, e.start, e.goal, args_.window, plan_options(args_), control));
      } catch (const Error& error) {
        if (error.code() == ErrorCode::kCancelled) throw;
        // A problem GHPF cannot take (start in a wall, goal cut off, the solve not converged, or
        // the window cutting every path) is a failure of the problem, not of the run.
        record = failure_of(args_.map, k, error);
      }
      record.extra["scen_optimal"] = e.optimal_length;
      record.extra["scen"] = args_.scen;
      record.extra["window"] = window;
      sink({std::move(record)});
      return true;
    });
  }

 private:
  CLI::App* command_ = nullptr;
  MovingAi3dArgs args_;
};

}  // namespace

std::unique_ptr<BenchSuite> make_movingai3d_suite(CLI::App& bench) {
  return std::make_unique<MovingAi3dSuite>(bench);
}

}  // namespace ghpf::cli
