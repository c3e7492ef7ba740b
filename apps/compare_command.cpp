// SPDX-License-Identifier: Apache-2.0
#include "compare_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli_values.hpp"
#include "compare_report.hpp"
#include "file_guard.hpp"
#include "ghpf/baselines/comparison.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/render/plan_picture.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

void check_outputs(const CompareArgs& a) {
  if (a.png_file.empty()) return;
  check_output_file(a.png_file, "--png", {".png"});
  std::vector<NamedFile> inputs = problem_input_files(a);
  check_no_overwrite(inputs, {{"--png", a.png_file}});
}

int block_side(const CompareArgs& a, const GridGeometry& g) {
  if (a.obstruct_size > 0) return a.obstruct_size;
  return std::max(3, std::min(g.nx, g.ny) / 16);
}

// The paths of a table over the map, in table order: ghpf red, then orange, cyan, white, violet
// (the render palette; docs/cli.md).
render::RgbImage picture(const CompareArgs& a, const FitnessMap& p, const ComparisonTable& t,
                         const Endpoint& start, const Endpoint& goal) {
  render::PlanScene scene;
  scene.fitness = &p;
  for (const baselines::PlannerRun& r : t.runs) {
    if (r.ok && r.mode != "cold") scene.paths.push_back(r.path);
  }
  scene.starts.push_back(start.point);
  scene.goals.push_back(goal.point);
  render::PictureOptions options;
  options.max_side_px = a.png_size;
  options.contour_count = 0;
  options.arrows = false;
  return render::draw_plan(scene, options);
}

std::string describe(const LoadedProblem& problem, const std::string& file) {
  const GridGeometry& g = problem.map.fitness.geometry();
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "ghpf compare: %s (%d x %d cells, %g m), start (%g, %g) m, goal (%g, %g) m",
                file.c_str(), g.nx, g.ny, g.resolution, problem.start.point.x,
                problem.start.point.y, problem.goal.point.x, problem.goal.point.y);
  return buffer;
}

// The replan line: D* Lite's repair against A* afresh, GHPF warm against cold.
std::string replan_summary(const std::vector<baselines::PlannerRun>& runs) {
  const auto find = [&](const char* planner, const char* mode) -> const baselines::PlannerRun* {
    for (const auto& r : runs) {
      if (r.planner == planner && r.mode == mode) return &r;
    }
    return nullptr;
  };
  const auto* dstar = find("dstar_lite", "incremental");
  const auto* astar = find("astar", "fresh");
  const auto* warm = find("ghpf", "warm");
  const auto* cold = find("ghpf", "cold");
  char buffer[512];
  std::string out = "replan:";
  if (dstar && astar) {
    std::snprintf(buffer, sizeof buffer,
                  " D* Lite %.3f ms incremental (%zu cells expanded) vs A* %.3f ms afresh (%zu);",
                  1e3 * dstar->seconds, dstar->expanded, 1e3 * astar->seconds, astar->expanded);
    out += buffer;
  }
  if (warm && cold) {
    std::snprintf(buffer, sizeof buffer,
                  " GHPF %.3f ms warm-started (%d iterations) vs %.3f ms cold (%d iterations)",
                  1e3 * warm->seconds, warm->iterations, 1e3 * cold->seconds, cold->iterations);
    out += buffer;
  }
  return out;
}

Json cells_json(const std::vector<baselines::CellChange>& changes) {
  Json cells = Json::array();
  for (const auto& c : changes) cells.push_back({c.cell.i, c.cell.j});
  return cells;
}

}  // namespace

CompareCommand::CompareCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "compare", "Plan with GHPF, A*, D* Lite and fast marching; score all paths the same way");
  command_->footer("Table columns, colours and exit codes: docs/cli.md");
  add_map_options(*command_, args_);
  add_problem_options(*command_, args_);
  add_solver_options(*command_, args_);
  auto* png = command_->add_option("--png", args_.png_file, "Draw all paths over the map")
                  ->type_name("PIC.png");
  command_->add_option("--png-size", args_.png_size, "Longest side of the picture, pixels")
      ->check(CLI::Range(16, 16384))
      ->capture_default_str()
      ->type_name("PX")
      ->needs(png);
  auto* obstruct = command_->add_flag(
      "--obstruct", args_.obstruct,
      "Then block the path's middle and replan (D* Lite incrementally, GHPF warm-started)");
  command_
      ->add_option("--obstruct-size", args_.obstruct_size,
                   "Side of the block in cells; default a sixteenth of the shorter side, >= 3")
      ->check(CLI::Range(1, 100000))
      ->type_name("N")
      ->needs(obstruct);
  command_->add_option("--frame-id", args_.frame_id, "header.frame_id of the poses in --json")
      ->capture_default_str();
  command_->add_flag("--json", args_.json, "Print the tables as one JSON object");
}

int CompareCommand::run(std::stop_token stop) const {
  check_problem_args(args_, "compare");
  check_outputs(args_);
  const LoadedProblem problem = load_problem(args_);
  SolveControl control;
  control.stop = std::move(stop);
  baselines::Comparison comparison(problem.map.fitness, problem.start.point, problem.goal.point,
                                   plan_options(args_), control);
  const std::string title = describe(problem, args_.map);
  const ComparisonTable before{title, comparison.run()};
  if (!baselines::reference_risk(before.runs)) {
    // A* and FMM agree on connectivity with GHPF; their error is the problem's.
    for (const auto& r : before.runs) {
      if (!r.ok && r.planner == "astar") throw Error(r.error, r.message);
    }
  }
  std::optional<ComparisonTable> after;
  std::vector<baselines::CellChange> block;
  int side = 0;
  if (args_.obstruct) {
    side = block_side(args_, problem.map.fitness.geometry());
    block = comparison.obstruct(side);
    after =
        ComparisonTable{"after blocking " + std::to_string(block.size()) +
                            " cells on the path (block side up to " + std::to_string(side) + ")",
                        comparison.rerun()};
  }
  if (!args_.png_file.empty()) {
    const ComparisonTable& shown = after ? *after : before;
    io::write_png(args_.png_file,
                  picture(args_, comparison.fitness(), shown, problem.start, problem.goal));
  }
  if (args_.json) {
    Json doc = {{"schema", "ghpf.compare/1"},
                {"map", args_.map},
                {"start", {problem.start.point.x, problem.start.point.y}},
                {"goal", {problem.goal.point.x, problem.goal.point.y}}};
    Json first = table_json(before, args_.frame_id);
    doc["optimum"] = first["optimum"];
    doc["planners"] = first["planners"];
    if (after) {
      Json second = table_json(*after, args_.frame_id);
      doc["obstruct"] = {{"side", side},
                         {"cells", cells_json(block)},
                         {"optimum", second["optimum"]},
                         {"planners", second["planners"]}};
    }
    if (!args_.png_file.empty()) doc["outputs"] = {{"png", args_.png_file}};
    std::cout << doc.dump() << '\n';
    return 0;
  }
  std::cout << table_text(before);
  if (after) std::cout << '\n' << table_text(*after) << replan_summary(after->runs) << '\n';
  return 0;
}

}  // namespace ghpf::cli
