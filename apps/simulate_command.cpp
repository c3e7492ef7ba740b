// SPDX-License-Identifier: Apache-2.0
#include "simulate_command.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "cli_values.hpp"
#include "file_guard.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/drift_io.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/plan/simulate.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "ghpf/render/volume_picture.hpp"
#include "report_format.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kOutcomes = 5;

void check_outputs(const SimulateArgs& a) {
  if (a.png_file.empty()) return;
  check_output_file(a.png_file, "--png", {".png"});
  std::vector<NamedFile> inputs = problem_input_files(a);
  for (auto& file : drift_input_files(a.drift)) inputs.push_back(std::move(file));
  check_no_overwrite(inputs, {{"--png", a.png_file}});
}

template <int D>
BasicSimulateOptions<D> simulate_options(const SimulateArgs& a) {
  BasicSimulateOptions<D> o;
  o.trials = a.trials;
  o.seed = a.seed;
  o.speed = a.speed;
  o.dt = a.dt;
  o.kick_size = a.kick_size;
  o.kick_rate = a.kick_rate;
  o.kick_rate_unit = a.kick_per == "second" ? KickRateUnit::kPerSecond : KickRateUnit::kPerMetre;
  o.walls = a.walls == "soft" ? WallRule::kSoft : WallRule::kSolid;
  o.time_limit = a.time_limit;
  o.goal_radius = a.goal_radius;
  o.lookahead = a.lookahead;
  o.recorded_trials = a.png_file.empty() ? 0 : a.png_trials;
  return o;
}

// Each shown trial adds its agents' trajectories in a group of four (the policy agent, then the
// first three replay agents), so an agent keeps its colour from trial to trial (draw_plan cycles
// four colours after the red first path). The slots of missing agents hold the goal point alone,
// a dot the goal marker covers.
template <int D>
std::vector<std::vector<Vec<D>>> shown_paths(const SimulateArgs& a,
                                             const BasicSimulationResult<D>& r,
                                             const Vec<D>& goal) {
  std::vector<std::vector<Vec<D>>> paths{r.policy.nominal};
  const int shown = std::min<int>(a.png_trials, static_cast<int>(r.policy.trials.size()));
  for (int k = 0; k < shown; ++k) {
    paths.push_back(r.policy.trials[static_cast<std::size_t>(k)].trajectory);
    for (std::size_t m = 0; m < 3; ++m) {
      paths.push_back(m < r.replays.size()
                          ? r.replays[m].trials[static_cast<std::size_t>(k)].trajectory
                          : std::vector<Vec<D>>{goal});
    }
  }
  return paths;
}

template <int D>
render::RgbImage picture(const SimulateArgs& a, const Fitness<D>& p,
                         const BasicPotential<D>& potential, const BasicSimulationResult<D>& r,
                         const Vec<D>& start, const Vec<D>& goal) {
  render::PictureOptions options;
  options.max_side_px = a.png_size;
  options.contour_count = 8;
  options.arrows = false;
  if constexpr (D == 2) {
    render::PlanScene scene;
    scene.fitness = &p;
    scene.potential = &potential;
    scene.paths = shown_paths(a, r, goal);
    scene.starts.push_back(start);
    scene.goals.push_back(goal);
    return render::draw_plan(scene, options);
  } else {
    render::VolumeScene scene;
    scene.fitness = &p;
    scene.potential = &potential;
    scene.paths = shown_paths(a, r, goal);
    scene.starts.push_back(start);
    scene.goal = goal;
    return render::draw_volume_plan(scene, options);
  }
}

template <int D>
Json point_array(const Vec<D>& p) {
  Json j = Json::array();
  for (int axis = 0; axis < D; ++axis) j.push_back(p[axis]);
  return j;
}

template <int D>
Json agent_json(const BasicAgentSummary<D>& s) {
  Json outcomes = Json::object();
  for (int k = 0; k < kOutcomes; ++k) {
    outcomes[trial_outcome_name(static_cast<TrialOutcome>(k))] = s.outcome_counts[k];
  }
  return {{"name", s.name},
          {"success_rate", s.success_rate},
          {"successes", s.successes},
          {"mean_time_s", s.successes > 0 ? number(s.mean_time) : Json(nullptr)},
          {"mean_deviation_m", number(s.mean_deviation)},
          {"max_deviation_m", number(s.max_deviation)},
          {"mean_risk_m", s.successes > 0 ? number(s.mean_risk) : Json(nullptr)},
          {"outcomes", std::move(outcomes)}};
}

template <int D>
std::string agent_line(const BasicAgentSummary<D>& s) {
  std::string out =
      format("%-18s %7.3f %9s %9.3f %9.3f %10s", s.name.c_str(), s.success_rate,
             s.successes > 0 ? format("%.2f", s.mean_time).c_str() : "-", s.mean_deviation,
             s.max_deviation, s.successes > 0 ? format("%.2f", s.mean_risk).c_str() : "-");
  for (int k = 1; k < kOutcomes; ++k) out += format(" %9d", s.outcome_counts[k]);
  return out + "\n";
}

}  // namespace

SimulateCommand::SimulateCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "simulate", "Follow the policy under random kicks and drift, against replaying a fixed path");
  command_->footer("Agents, failures and figures: docs/simulate.md; exit codes: docs/cli.md");
  add_map_options(*command_, args_, /*volumes=*/true);
  add_problem_options(*command_, args_);
  add_solver_options(*command_, args_);
  SimulateArgs& a = args_;
  command_->add_option("--trials", a.trials, "Trials per agent")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str()
      ->type_name("N");
  command_->add_option("--seed", a.seed, "Seed of the disturbances")
      ->capture_default_str()
      ->type_name("S");
  command_->add_option("--speed", a.speed, "The agents' own speed, m/s")
      ->check(kPositive)
      ->capture_default_str()
      ->type_name("V");
  command_->add_option("--dt", a.dt, "Control step, s; 0 = a quarter cell at --speed")
      ->check(kNonNegative)
      ->capture_default_str()
      ->type_name("S");
  command_->add_option("--kick-size", a.kick_size, "Each kick moves the agent this far, m")
      ->check(kNonNegative)
      ->capture_default_str()
      ->type_name("M");
  command_->add_option("--kick-rate", a.kick_rate, "Mean kicks per --kick-per unit (Poisson)")
      ->check(kNonNegative)
      ->capture_default_str()
      ->type_name("R");
  command_->add_option("--kick-per", a.kick_per, "Kick rate per metre travelled or per second")
      ->transform(CLI::IsMember({"metre", "second"}, CLI::ignore_case))
      ->capture_default_str()
      ->type_name("metre|second");
  command_
      ->add_option("--walls", a.walls,
                   "solid: in a P = 0 cell by any cause fails; soft: a kick may throw the agent "
                   "inside, it must get out")
      ->transform(CLI::IsMember({"solid", "soft"}, CLI::ignore_case))
      ->capture_default_str()
      ->type_name("solid|soft");
  command_->add_option("--time-limit", a.time_limit, "s; 0 = 4 x GHPF path length / speed + 10 s")
      ->check(kNonNegative)
      ->capture_default_str()
      ->type_name("S");
  command_
      ->add_option("--goal-radius", a.goal_radius, "Reached within this distance, m; 0 = a cell")
      ->check(kNonNegative)
      ->capture_default_str()
      ->type_name("M");
  command_
      ->add_option("--lookahead", a.lookahead, "Path trackers aim this far ahead, m; 0 = 2 cells")
      ->check(kNonNegative)
      ->capture_default_str()
      ->type_name("M");
  command_
      ->add_option("--replay", a.replay,
                   "How the fixed paths are replayed: track (steer back to the path), open-loop "
                   "(the planned motion as it is), or both")
      ->transform(CLI::IsMember({"track", "open-loop", "both"}, CLI::ignore_case))
      ->capture_default_str()
      ->type_name("MODE");
  command_->add_flag("--astar", a.astar, "Also replay the A* path");
  auto* drift = command_
                    ->add_option("--drift", a.drift.spec,
                                 "Drift, m/s, as in ghpf plan --drift (a disturbance here)")
                    ->check(kNotEmpty)
                    ->type_name("SPEC");
  command_->add_option("--drift-vars", a.drift.variables, "NetCDF variables of the drift")
      ->type_name("U,V")
      ->needs(drift);
  command_->add_option("--drift-time", a.drift.time_index, "NetCDF time index")
      ->check(kCount)
      ->type_name("K")
      ->needs(drift);
  command_->add_option("--drift-region", a.drift.region, "Lon/lat box the map spans, degrees")
      ->type_name("LON0,LAT0,LON1,LAT1")
      ->needs(drift);
  auto* png = command_->add_option("--png", a.png_file, "Draw trajectories of the first trials")
                  ->type_name("PIC.png");
  command_->add_option("--png-size", a.png_size, "Longest side of the picture, pixels")
      ->check(CLI::Range(16, 16384))
      ->capture_default_str()
      ->type_name("PX")
      ->needs(png);
  command_->add_option("--png-trials", a.png_trials, "Trials drawn")
      ->check(CLI::Range(1, 100))
      ->capture_default_str()
      ->type_name("K")
      ->needs(png);
  command_->add_flag("--json", a.json, "Print the figures as one JSON object");
}

namespace {

template <int D>
int run_simulate(const SimulateArgs& a, std::stop_token stop) {
  if constexpr (D == 2) {
    check_problem_args(a, "simulate");
  } else {
    if (a.astar) {
      throw Error(ErrorCode::kUsage, "--astar: A* is a map baseline; '" + a.map + "' is a volume");
    }
    check_volume_problem_args(a);
  }
  check_outputs(a);
  const io::DriftLoadOptions drift_load = check_drift_request<D>(a.drift);
  const BasicLoadedProblem<D> problem = [&] {
    if constexpr (D == 2) {
      return load_problem(a);
    } else {
      return load_volume_problem(a);
    }
  }();
  const Fitness<D>& p = problem.map.fitness;
  SolveControl control;
  control.stop = std::move(stop);
  const BasicPlanResult<D> plan_result =
      plan(p, problem.start.point, problem.goal.point, plan_options(a), control);
  if (!plan_result.path.reached_goal()) {
    throw Error(ErrorCode::kInternal, "the traced path stopped before the goal");
  }

  std::optional<io::BasicLoadedDrift<D>> drift;
  BasicSimulateOptions<D> options = simulate_options<D>(a);
  if (a.drift.given()) {
    drift = io::load_drift(a.drift.spec, p.geometry(), drift_load);
    options.drift = &drift->field;
  }
  std::vector<std::pair<std::string, std::vector<Vec<D>>>> paths{{"ghpf", plan_result.path.points}};
  if constexpr (D == 2) {
    if (a.astar) {
      const baselines::GridPath cells = baselines::astar(p, problem.start.cell, problem.goal.cell);
      paths.emplace_back("astar", baselines::world_path(p.geometry(), cells.cells,
                                                        problem.start.point, problem.goal.point));
    }
  }
  std::vector<BasicReplayPath<D>> replays;
  for (const auto& [name, points] : paths) {
    if (a.replay != "open-loop") replays.push_back({name + "-track", points, ReplayMode::kTrack});
    if (a.replay != "track") {
      replays.push_back({name + "-open-loop", points, ReplayMode::kOpenLoop});
    }
  }
  const BasicSimulationResult<D> r =
      simulate<D>(p, plan_result.potential, problem.start.point, problem.goal.point,
                  plan_result.path.points, replays, options, control);

  if (!a.png_file.empty()) {
    io::write_png(a.png_file,
                  picture(a, p, plan_result.potential, r, problem.start.point, problem.goal.point));
  }
  const Geometry<D>& g = p.geometry();
  if (a.json) {
    Json agents = Json::array();
    Json rates = Json::object();
    agents.push_back(agent_json(r.policy));
    rates[r.policy.name] = r.policy.success_rate;
    for (const BasicAgentSummary<D>& s : r.replays) {
      agents.push_back(agent_json(s));
      rates[s.name] = s.success_rate;
    }
    Json doc = {{"schema", "ghpf.simulate/1"},
                {"map", a.map},
                {"start", point_array<D>(problem.start.point)},
                {"goal", point_array<D>(problem.goal.point)},
                {"trials", a.trials},
                {"seed", a.seed},
                {"speed", a.speed},
                {"dt", r.dt},
                {"time_limit", r.time_limit},
                {"goal_radius", r.goal_radius},
                {"lookahead", r.lookahead},
                {"gamma", a.gamma},
                {"floor", a.floor},
                {"kicks", {{"size", a.kick_size}, {"rate", a.kick_rate}, {"per", a.kick_per}}},
                {"walls", a.walls},
                {"drift", drift ? Json(drift->description) : Json(nullptr)},
                {"path_length", plan_result.metrics.length},
                {"success_rate", std::move(rates)},
                {"agents", std::move(agents)}};
    if (!a.png_file.empty()) doc["outputs"] = {{"png", a.png_file}};
    std::cout << doc.dump() << '\n';
    return 0;
  }
  const std::string size = D == 2 ? format("%d x %d cells", g.nx, g.ny)
                                  : format("%d x %d x %d voxels", g.nx, g.ny, g.extent(2));
  std::cout << format(
      "ghpf simulate: %s (%s, %g m), %d trials, seed %llu, kicks %g m at %g per %s, walls %s%s\n",
      a.map.c_str(), size.c_str(), g.resolution, a.trials, static_cast<unsigned long long>(a.seed),
      a.kick_size, a.kick_rate, a.kick_per.c_str(), a.walls.c_str(),
      drift ? (", drift " + drift->description).c_str() : "");
  std::cout << format("%-18s %7s %9s %9s %9s %10s %9s %9s %9s %9s\n", "agent", "success", "time s",
                      "dev m", "dev max m", "risk m", "collision", "left_map", "stuck", "time_out");
  std::cout << agent_line(r.policy);
  for (const BasicAgentSummary<D>& s : r.replays) std::cout << agent_line(s);
  return 0;
}

}  // namespace

int SimulateCommand::run(std::stop_token stop) const {
  // A volume (.3dmap, .vtk, a 3-D .npy): the same trials in three dimensions.
  if (io::is_volume_map(args_.map, args_.map_format)) {
    return run_simulate<3>(args_, std::move(stop));
  }
  return run_simulate<2>(args_, std::move(stop));
}

}  // namespace ghpf::cli
