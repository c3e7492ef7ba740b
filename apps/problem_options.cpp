// SPDX-License-Identifier: Apache-2.0
#include "problem_options.hpp"

#include "ghpf/potential/screened_potential.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/solver/solver.hpp"
#include "problem_ends.hpp"

namespace ghpf::cli {

const CLI::Validator kPositive(
    [](const std::string& text) {
      double value = 0.0;
      const bool ok = CLI::detail::lexical_cast(text, value) && value > 0.0 && std::isfinite(value);
      return ok ? std::string() : "must be a positive number, got '" + text + "'";
    },
    "POSITIVE");

namespace {

io::MapFormat map_format(const std::string& name) {
  static const std::map<std::string, io::MapFormat> kFormats = {
      {"auto", io::MapFormat::kAuto},
      {"nav2", io::MapFormat::kNav2Yaml},
      {"image", io::MapFormat::kImage},
      {"movingai", io::MapFormat::kMovingAi},
      {"npy", io::MapFormat::kNpy}};
  const auto it = kFormats.find(name);  // CLI11 has already folded the case and checked the name
  if (it == kFormats.end()) throw Error(ErrorCode::kUsage, "--map-format: unknown '" + name + "'");
  return it->second;
}

/// nav2 YAML and MovingAI files place themselves; an override the loader would ignore is a
/// mistake worth saying so.
void check_overrides_apply(const ProblemArgs& a, const io::LoadedMap& map) {
  if (map.kind != "nav2" && map.kind != "movingai") return;
  const char* option = a.resolution > 0.0  ? "--resolution"
                       : !a.origin.empty() ? "--origin"
                                           : nullptr;
  if (option == nullptr) return;
  throw Error(ErrorCode::kUsage, std::string(option) + " applies to image and .npy maps; '" +
                                     a.map + "' (" + map.kind + ") places itself");
}

void place_from_scenario(const ProblemArgs& a, LoadedProblem& out) {
  const GridGeometry& g = out.map.fitness.geometry();
  const auto entries = io::read_movingai_scen(a.scen);
  if (a.scen_index < 0 || static_cast<std::size_t>(a.scen_index) >= entries.size()) {
    throw Error(ErrorCode::kUsage, "--scen-index " + std::to_string(a.scen_index) + ": '" + a.scen +
                                       "' has problems 0.." +
                                       std::to_string(static_cast<long>(entries.size()) - 1));
  }
  const io::ScenarioEntry& e = entries[static_cast<std::size_t>(a.scen_index)];
  if (e.width != g.nx || e.height != g.ny) {
    // A scenario written for another map is the file's mismatch (exit 4), not a bad start.
    throw Error(ErrorCode::kFormat, "'" + a.scen + "' is for a " + std::to_string(e.width) + " x " +
                                        std::to_string(e.height) + " map, but '" + a.map + "' is " +
                                        std::to_string(g.nx) + " x " + std::to_string(g.ny));
  }
  out.start = at_cell<2>(g, io::scenario_start_cell(e), "start");
  out.goal = at_cell<2>(g, io::scenario_goal_cell(e), "goal");
  out.scenario = ScenarioProblem{a.scen_index, e.optimal_length};
}

}  // namespace

void add_map_options(CLI::App& command, ProblemArgs& args, bool volumes) {
  command
      .add_option("--map", args.map,
                  volumes ? "Map: nav2 .yaml, image .pgm/.png, MovingAI .map, .npy; volume: "
                            "MovingAI .3dmap, VTK .vtk, 3-D .npy"
                          : "Map: nav2 .yaml, image .pgm/.png, MovingAI .map, .npy")
      ->required()
      ->type_name("MAP");
  std::vector<std::string> formats{"auto", "nav2", "image", "movingai", "npy"};
  if (volumes) formats.insert(formats.end(), {"movingai3d", "vtk"});
  command.add_option("--map-format", args.map_format, "Map kind; auto = by extension")
      ->transform(CLI::IsMember(formats, CLI::ignore_case))
      ->capture_default_str()
      ->type_name("FORMAT");
  command.add_option("--resolution", args.resolution, "Metres per cell (images and .npy)")
      ->check(kPositive)
      ->type_name("R");
  command.add_option("--origin", args.origin, "Lower-left corner of cell (0,0), metres")
      ->type_name("X,Y");
  command.add_option("--unknown", args.unknown_fitness, "P of nav2 unknown cells")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->type_name("P");
}

void add_problem_options(CLI::App& command, ProblemArgs& args) {
  auto* start =
      command.add_option("--start", args.start, "Start in world metres")->type_name("X,Y");
  auto* start_cell = command
                         .add_option("--start-cell", args.start_cell,
                                     "Start cell: column I, row J from the south edge")
                         ->type_name("I,J");
  auto* goal = command.add_option("--goal", args.goal, "Goal in world metres")->type_name("X,Y");
  auto* goal_cell = command
                        .add_option("--goal-cell", args.goal_cell,
                                    "Goal cell: column I, row J from the south edge")
                        ->type_name("I,J");
  start->excludes(start_cell);
  goal->excludes(goal_cell);
  auto* scen =
      command.add_option("--scen", args.scen, "MovingAI .scen file: start and goal from problem K")
          ->type_name("FILE")
          ->excludes(start)
          ->excludes(start_cell)
          ->excludes(goal)
          ->excludes(goal_cell);
  command.add_option("--scen-index", args.scen_index, "Problem of --scen, from 0")
      ->check(kCount)
      ->capture_default_str()
      ->type_name("K")
      ->needs(scen);
}

void add_solver_options(CLI::App& command, SolverArgs& args) {
  // No range check here: the library's (exit 2) names the range and catches NaN too.
  command.add_option("--gamma", args.gamma, "Solve with sigma = P^G: sharper paths (1..16)")
      ->capture_default_str()
      ->type_name("G");
  command.add_option("--floor", args.floor, "Solve with max(P, EPS): a field inside P = 0")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->type_name("EPS");
  command.add_option("--solver", args.solver, "Linear solver")
      ->check(CLI::IsMember(solver_names()))
      ->capture_default_str();
  command.add_option("--tol", args.tolerance, "Relative residual tolerance")
      ->check(kPositive)
      ->capture_default_str();
  command.add_option("--max-iter", args.max_iterations, "Iteration limit; 0 = solver default")
      ->check(kCount)
      ->capture_default_str()
      ->type_name("N");
  command
      .add_option("--objective", args.objective,
                  "harmonic: the paper's field (eq. 10); risk: a screened field whose paths "
                  "approach the least risk (eq. 5)")
      ->check(CLI::IsMember({"harmonic", "risk"}))
      ->capture_default_str();
  command
      .add_option("--epsilon", args.epsilon,
                  "The risk objective's screening length, cells (0 = 3.5)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->type_name("CELLS");
  command
      .add_option("--risk-faces", args.risk_faces,
                  "The risk objective's face conductances: mean (P^2, harmonic mean) or fitted "
                  "(exponentially fitted to each face's cost: exact for any --epsilon) or "
                  "fitted9 (fitted, 9-point stencil: maps only)")
      ->check(CLI::IsMember({"mean", "fitted", "fitted9"}))
      ->capture_default_str();
  command
      .add_option("--fan", args.fan,
                  "Best of the fan: also trace from K points a cell around the start and keep "
                  "the least-risk path (0 = the start's streamline)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str()
      ->type_name("K");
}

io::MapLoadOptions map_load_options(const ProblemArgs& a) {
  io::MapLoadOptions options;
  options.format = map_format(a.map_format);
  options.unknown_fitness = a.unknown_fitness;
  if (a.resolution > 0.0) options.resolution = a.resolution;
  if (!a.origin.empty()) options.origin = parse_point(a.origin, "--origin");
  return options;
}

void check_problem_args(const ProblemArgs& a, std::string_view command, bool start_optional) {
  // A volume given to a 2D-only command: say so, not that its X,Y,Z start is malformed.
  if (io::is_volume_map(a.map, a.map_format)) {
    throw Error(ErrorCode::kUsage, std::string(command) + ": '" + a.map + "' is a volume; " +
                                       std::string(command) +
                                       " takes 2D maps (ghpf plan takes volumes)");
  }
  check_ends<2>(a, command, start_optional);
  map_load_options(a);
}

std::vector<NamedFile> problem_input_files(const ProblemArgs& a) {
  std::vector<NamedFile> files = map_input_files(a.map);
  if (!a.scen.empty()) files.push_back({"--scen", a.scen});
  return files;
}

LoadedProblem load_problem(const ProblemArgs& a, bool start_optional) {
  const auto began = std::chrono::steady_clock::now();
  LoadedProblem out;
  out.map = io::load_map(a.map, map_load_options(a));
  out.load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  check_overrides_apply(a, out.map);
  if (!a.scen.empty()) {
    place_from_scenario(a, out);
  } else {
    place_ends(a, start_optional, out);
  }
  return out;
}

PlanOptions plan_options(const SolverArgs& a) {
  // solve_potential checks it too, but compare and bench report a planner's failure per row: a
  // bad --gamma is the command line's error, said once, before anything runs.
  if (!(a.gamma >= 1.0 && a.gamma <= kMaxGamma)) {
    std::ostringstream msg;
    msg << "--gamma: gamma must lie in [1, " << kMaxGamma << "], got " << a.gamma;
    throw Error(ErrorCode::kUsage, msg.str());
  }
  PlanOptions options;
  options.potential.gamma = a.gamma;
  options.potential.floor = a.floor;
  options.potential.solver = a.solver;
  options.potential.solver_params.rel_tol = a.tolerance;
  options.potential.solver_params.max_iterations = a.max_iterations;
  options.potential.objective = a.objective == "risk" ? Objective::kRisk : Objective::kHarmonic;
  options.potential.epsilon_cells = a.epsilon;
  options.potential.risk_faces = a.risk_faces == "fitted9"  ? RiskFaces::kFitted9
                                 : a.risk_faces == "fitted" ? RiskFaces::kFitted
                                                            : RiskFaces::kMean;
  options.trace.fan = a.fan;
  if (options.potential.objective == Objective::kRisk) {
    check_risk_options(options.potential);  // --gamma / --floor with risk: the usage error, once
  } else if (a.epsilon != 0.0) {
    throw Error(ErrorCode::kUsage, "--epsilon is the risk objective's: give --objective risk");
  } else if (a.risk_faces != "mean") {
    throw Error(ErrorCode::kUsage, "--risk-faces is the risk objective's: give --objective risk");
  }
  return options;
}

// ---- the ends, on maps and in volumes ------------------------------------------------------

template <int D>
EndSpec<D> parse_end(const std::string& point, const std::string& cell, const char* name) {
  EndSpec<D> spec;
  const std::string option = std::string("--") + name;
  if constexpr (D == 2) {
    if (!point.empty()) spec.point = parse_point(point, option);
    if (!cell.empty()) spec.cell = parse_cell(cell, option + "-cell");
  } else {
    if (!point.empty()) spec.point = parse_point3(point, option);
    if (!cell.empty()) spec.cell = parse_voxel(cell, option + "-cell");
  }
  return spec;
}

template <int D>
void check_ends(const ProblemArgs& a, std::string_view command, bool start_optional) {
  const EndSpec<D> start = parse_end<D>(a.start, a.start_cell, "start");
  const EndSpec<D> goal = parse_end<D>(a.goal, a.goal_cell, "goal");
  if (!a.scen.empty()) return;
  auto require = [&](const EndSpec<D>& spec, const char* name) {
    if (spec.point || spec.cell) return;
    throw Error(ErrorCode::kUsage,
                std::string(command) + ": give --" + name +
                    (D == 2 ? " X,Y or --" : " X,Y,Z or --") + name +
                    (D == 2 ? "-cell I,J (or --scen FILE)"
                            : "-cell I,J,K (or --scen FILE.3dscen) for a volume"));
  };
  if (!start_optional) require(start, "start");
  require(goal, "goal");
}

template <int D>
BasicEndpoint<D> at_cell(const Geometry<D>& g, const Index<D>& c, const char* name) {
  if (!g.contains(c)) {
    std::string size;
    for (int axis = 0; axis < D; ++axis) {
      size += (axis > 0 ? " x " : "") + std::to_string(g.extent(axis));
    }
    throw Error(ErrorCode::kInvalidProblem, std::string(name) + " " + kCellWord<D> + " " +
                                                index_text(c) + " is outside the " + kGridWord<D> +
                                                " (" + size + " " + kCellWord<D> + "s)");
  }
  return {g.cell_center(c), c};
}

template <int D>
void place_ends(const ProblemArgs& a, bool start_optional, BasicLoadedProblem<D>& out) {
  const Geometry<D>& g = out.map.fitness.geometry();
  auto place = [&](const EndSpec<D>& spec, const char* name) -> BasicEndpoint<D> {
    if (spec.cell) return at_cell<D>(g, *spec.cell, name);
    return {*spec.point, locate(g, *spec.point, name)};
  };
  const EndSpec<D> start = parse_end<D>(a.start, a.start_cell, "start");
  out.has_start = start.point || start.cell || !start_optional;
  if (out.has_start) out.start = place(start, "start");
  out.goal = place(parse_end<D>(a.goal, a.goal_cell, "goal"), "goal");
}

template EndSpec<2> parse_end<2>(const std::string&, const std::string&, const char*);
template EndSpec<3> parse_end<3>(const std::string&, const std::string&, const char*);
template void check_ends<2>(const ProblemArgs&, std::string_view, bool);
template void check_ends<3>(const ProblemArgs&, std::string_view, bool);
template BasicEndpoint<2> at_cell<2>(const Geometry<2>&, const Index<2>&, const char*);
template BasicEndpoint<3> at_cell<3>(const Geometry<3>&, const Index<3>&, const char*);
template void place_ends<2>(const ProblemArgs&, bool, BasicLoadedProblem<2>&);
template void place_ends<3>(const ProblemArgs&, bool, BasicLoadedProblem<3>&);

}  // namespace ghpf::cli
