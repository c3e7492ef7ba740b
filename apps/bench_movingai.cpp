// SPDX-License-Identifier: Apache-2.0
// `ghpf bench movingai MAP SCEN`: the problems of a MovingAI .scen file on its .map, binary or
// blurred into a probabilistic map, planned by every planner of the comparison.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "bench_suites.hpp"
#include "ghpf/baselines/comparison.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/maptools/blur.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

namespace {

/// P = (G_sigma * free) on free cells, 0 on blocked ones (free = 1 where P > 0): ground near
/// walls becomes less fit, walls stay walls, so connectivity is that of the binary map. The blur
/// is the map-tools one (mirrored edges, so the map edge is not a wall); sigma in cells.
FitnessMap blur_binary_map(const FitnessMap& p, double sigma_cells) {
  if (!(sigma_cells > 0.0)) return p;
  maptools::Layer free(p.geometry(), 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) free.storage()[k] = p.storage()[k] > 0.0 ? 1.0 : 0.0;
  const maptools::Layer blurred =
      maptools::gaussian_blur(free, sigma_cells * p.geometry().resolution);
  FitnessMap out(p.geometry(), 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (free.storage()[k] > 0.0) out.storage()[k] = std::clamp(blurred.storage()[k], 1e-6, 1.0);
  }
  return out;
}

struct MovingAiArgs : SolverArgs {
  std::string map;
  std::string scen;
  double blur = 0.0;  ///< Gaussian sigma in cells; 0 = the binary map
  BenchCommonArgs common;
};

class MovingAiSuite final : public BenchSuite {
 public:
  explicit MovingAiSuite(CLI::App& bench) {
    command_ = bench.add_subcommand("movingai", "MovingAI .map with its .scen problems");
    command_->add_option("map", args_.map, "MovingAI .map file")->required()->type_name("MAP");
    command_->add_option("scen", args_.scen, "Its .scen file")->required()->type_name("SCEN");
    command_
        ->add_option("--blur", args_.blur,
                     "Blur into a probabilistic map: Gaussian sigma in cells (walls stay P = 0)")
        ->check(CLI::Range(0.0, 1000.0))
        ->capture_default_str()
        ->type_name("SIGMA");
    add_solver_options(*command_, args_);
    add_bench_common_options(*command_, args_.common);
  }

  bool selected() const override { return command_->parsed(); }
  const BenchCommonArgs& common() const override { return args_.common; }
  std::vector<NamedFile> inputs() const override {
    return {{"MAP", args_.map}, {"SCEN", args_.scen}};
  }
  void check() const override {}
  std::string reference() const override {
    return "the least-risk path of least_risk (16-connected, exact), A*, D* Lite and FMM";
  }

  void run(const Sink& sink, std::stop_token stop) const override {
    const FitnessMap binary = io::read_movingai_map(args_.map);
    const std::vector<io::ScenarioEntry> problems = io::read_movingai_scen(args_.scen);
    const GridGeometry& g = binary.geometry();
    for (const io::ScenarioEntry& e : problems) {
      if (e.width != g.nx || e.height != g.ny) {
        // The scenario file does not belong to this map: a file mismatch (exit 4), as in plan.
        throw Error(ErrorCode::kFormat, "'" + args_.scen + "' is for a " + std::to_string(e.width) +
                                            " x " + std::to_string(e.height) + " map, but '" +
                                            args_.map + "' is " + std::to_string(g.nx) + " x " +
                                            std::to_string(g.ny));
      }
    }
    const FitnessMap p = blur_binary_map(binary, args_.blur);
    SolveControl control;
    control.stop = stop;
    for_each_problem(problems.size(), args_.common, stop, [&](std::size_t k) {
      const io::ScenarioEntry& e = problems[k];
      const CellIndex s = io::scenario_start_cell(e);
      const CellIndex t = io::scenario_goal_cell(e);
      if (s == t) return false;  // a zero-length problem: nothing to compare
      nlohmann::ordered_json extra = {{"scen", args_.scen},
                                      {"bucket", e.bucket},
                                      {"scen_optimal", e.optimal_length},
                                      {"blur", args_.blur}};
      std::vector<baselines::PlannerRun> runs;
      try {
        baselines::Comparison comparison(p, g.cell_center(s), g.cell_center(t), plan_options(args_),
                                         control);
        runs = comparison.run();
      } catch (const Error& error) {
        if (error.code() == ErrorCode::kCancelled) throw;
        // A problem no planner can take (a start on a wall): every planner fails it.
        for (const std::string& planner : baselines::comparison_planners()) {
          baselines::PlannerRun r;
          r.planner = planner;
          r.mode = "fresh";
          r.error = error.code();
          r.message = error.what();
          runs.push_back(r);
        }
      }
      sink(records_of("movingai", args_.map, k, runs, extra));
      return true;
    });
  }

 private:
  CLI::App* command_ = nullptr;
  MovingAiArgs args_;
};

}  // namespace

std::unique_ptr<BenchSuite> make_movingai_suite(CLI::App& bench) {
  return std::make_unique<MovingAiSuite>(bench);
}

}  // namespace ghpf::cli
