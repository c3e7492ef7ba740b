// SPDX-License-Identifier: Apache-2.0
// ghpf.simulate: the policy agent against replayed fixed paths under the same seeded kicks and
// drift, as `ghpf simulate` (docs/simulate.md), on a map or, for a 3D P, in a volume. Plan and
// trials run with the GIL released.
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "drift_array.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/error.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/simulate.hpp"
#include "grid_dispatch.hpp"
#include "maps.hpp"
#include "plan_options.hpp"
#include "solve_guard.hpp"

namespace ghpf::python {
namespace {

constexpr int kOutcomes = 5;

/// What ghpf.simulate returns: the plan whose potential and path the agents used, and the
/// trials. One object, so the arrays over either stay valid while any view is alive.
template <int D>
struct Simulation {
  BasicPlanResult<D> plan;
  BasicSimulationResult<D> result;
};

KickRateUnit kick_unit_from(const std::string& name) {
  if (name == "metre") return KickRateUnit::kPerMetre;
  if (name == "second") return KickRateUnit::kPerSecond;
  throw Error(ErrorCode::kUsage, "kick_per: unknown '" + name + "' (metre or second)");
}

WallRule walls_from(const std::string& name) {
  if (name == "solid") return WallRule::kSolid;
  if (name == "soft") return WallRule::kSoft;
  throw Error(ErrorCode::kUsage, "walls: unknown '" + name + "' (solid or soft)");
}

void check_replay(const std::string& replay) {
  if (replay != "track" && replay != "open-loop" && replay != "both" && replay != "none") {
    throw Error(ErrorCode::kUsage,
                "replay: unknown '" + replay + "' (track, open-loop, both or none)");
  }
}

// The replay agents `ghpf simulate --replay R [--astar]` runs, in its order.
template <int D>
std::vector<BasicReplayPath<D>> replay_paths(const std::string& replay, bool with_astar,
                                             const Fitness<D>& p,
                                             const std::vector<Vec<D>>& ghpf_path,
                                             const Vec<D>& start, const Vec<D>& goal) {
  std::vector<std::pair<std::string, std::vector<Vec<D>>>> paths{{"ghpf", ghpf_path}};
  if constexpr (D == 2) {
    if (with_astar) {
      const GridGeometry& g = p.geometry();
      const baselines::GridPath cells =
          baselines::astar(p, locate(g, start, "start"), locate(g, goal, "goal"));
      paths.emplace_back("astar", baselines::world_path(g, cells.cells, start, goal));
    }
  }
  std::vector<BasicReplayPath<D>> out;
  if (replay == "none") return out;
  for (const auto& [name, points] : paths) {
    if (replay != "open-loop") out.push_back({name + "-track", points, ReplayMode::kTrack});
    if (replay != "track") out.push_back({name + "-open-loop", points, ReplayMode::kOpenLoop});
  }
  return out;
}

py::object simulate_py(const py::handle& p, const py::handle& start, const py::handle& goal,
                       std::optional<double> resolution, const py::object& origin, double gamma,
                       double floor, const std::string& solver, double tol, double abs_tol,
                       int max_iter, int trials, std::uint64_t seed, double speed, double dt,
                       double kick_size, double kick_rate, const std::string& kick_per,
                       const std::string& walls, double time_limit, double goal_radius,
                       double lookahead, const std::string& replay, bool with_astar,
                       const py::handle& drift_array, int recorded_trials, py::object progress,
                       const std::string& objective, double epsilon) {
  PlanOptions plan_options;
  plan_options.potential = potential_options(floor, solver, tol, abs_tol, max_iter, gamma);
  set_objective(plan_options.potential, objective, epsilon);  // as `ghpf simulate --objective`
  return on_fitness(p, resolution, origin, [&](const auto& fitness) -> py::object {
    constexpr int D = std::decay_t<decltype(fitness)>::dim;
    BasicSimulateOptions<D> o;
    o.trials = trials;  // simulate checks the numbers, naming them
    o.seed = seed;
    o.speed = speed;
    o.dt = dt;
    o.kick_size = kick_size;
    o.kick_rate = kick_rate;
    o.kick_rate_unit = kick_unit_from(kick_per);
    o.walls = walls_from(walls);
    check_replay(replay);  // before the plan, as every name here
    if (D == 3 && with_astar) {
      throw Error(ErrorCode::kUsage,
                  "astar: the A* replay plans on a map's cells; a volume has no A* baseline");
    }
    o.time_limit = time_limit;
    o.goal_radius = goal_radius;
    o.lookahead = lookahead;
    o.recorded_trials = recorded_trials;
    std::optional<BasicDriftField<D>> drift;
    if (!drift_array.is_none()) {
      drift = drift_from_array(drift_array, fitness.geometry());
      o.drift = &*drift;
    }
    const Vec<D> from = point_from<D>(start, "start");
    const Vec<D> to = point_from<D>(goal, "goal");
    SolveGuard guard(std::move(progress));
    return py::cast(guarded(guard, [&](const SolveControl& control) {
      Simulation<D> s{plan(fitness, from, to, plan_options, control), {}};
      if (!s.plan.path.reached_goal()) {  // as `ghpf simulate`: trace_path reaches the goal
        throw Error(ErrorCode::kInternal, "the traced path stopped before the goal");
      }
      const std::vector<BasicReplayPath<D>> replays =
          replay_paths(replay, with_astar, fitness, s.plan.path.points, from, to);
      s.result =
          simulate(fitness, s.plan.potential, from, to, s.plan.path.points, replays, o, control);
      return s;
    }));
  });
}

template <int D>
py::dict outcome_dict(const BasicAgentSummary<D>& a) {
  py::dict d;
  for (int k = 0; k < kOutcomes; ++k) {
    d[trial_outcome_name(static_cast<TrialOutcome>(k))] = a.outcome_counts[k];
  }
  return d;
}

// Python objects over C++ parts of `self` that keep `self` alive.
template <class T>
py::list list_of(std::vector<T>& items, py::handle self) {
  py::list out;
  for (T& item : items)
    out.append(py::cast(&item, py::return_value_policy::reference_internal, self));
  return out;
}

// The result types on a map (TrialResult, AgentSummary, SimulationResult) or a volume (the same
// names with a Volume prefix); `prefix` is "" or "Volume".
template <int D>
void bind_types(py::module_& m, const std::string& prefix) {
  using Trial = BasicTrialResult<D>;
  using Agent = BasicAgentSummary<D>;
  using Result = Simulation<D>;
  const char* points = D == 2 ? "(N, 2) float64 (x, y)" : "(N, 3) float64 (x, y, z)";
  py::class_<Trial>(m, (prefix + "TrialResult").c_str(), "One trial of one agent.")
      .def_property_readonly(
          "outcome", [](const Trial& t) { return std::string(trial_outcome_name(t.outcome)); },
          "'reached', 'collision', 'left_map', 'stuck' or 'time_out'")
      .def_readonly("time", &Trial::time, "s, at the end of the trial")
      .def_readonly("travelled", &Trial::travelled, "m moved under the agent's own command")
      .def_readonly("mean_deviation", &Trial::mean_deviation,
                    "m, mean over control steps of the distance to the nominal path")
      .def_readonly("max_deviation", &Trial::max_deviation, "m")
      .def_readonly("risk", &Trial::risk,
                    "m, integral of 1/P along the agent's own motion (eq. 5), not across kicks")
      .def_readonly("kicks", &Trial::kicks)
      .def_property_readonly(
          "trajectory",
          [](py::object self) { return points_view(self.cast<Trial&>().trajectory, self); },
          (std::string("read-only ") + points +
           " metres; empty unless the trial is one of the first recorded_trials")
              .c_str());
  py::class_<Agent>(m, (prefix + "AgentSummary").c_str(), "One agent over all trials.")
      .def_readonly("name", &Agent::name,
                    "'policy', or the replay's: 'ghpf-track', 'astar-open-loop', ...")
      .def_property_readonly(
          "nominal", [](py::object self) { return points_view(self.cast<Agent&>().nominal, self); },
          (std::string("read-only ") + points + " metres: the path deviations are measured from")
              .c_str())
      .def_property_readonly(
          "trials", [](py::object self) { return list_of(self.cast<Agent&>().trials, self); },
          "list of TrialResult, trial k at index k")
      .def_readonly("successes", &Agent::successes)
      .def_readonly("success_rate", &Agent::success_rate, "successes / trials")
      .def_readonly("mean_time", &Agent::mean_time, "s, over successful trials (0 if none)")
      .def_readonly("mean_deviation", &Agent::mean_deviation,
                    "m, mean over all trials of the per-trial mean")
      .def_readonly("max_deviation", &Agent::max_deviation, "m, over all trials")
      .def_readonly("mean_risk", &Agent::mean_risk,
                    "m, over successful trials (inf if one crossed P = 0)")
      .def_property_readonly("outcomes", &outcome_dict<D>,
                             "trials per outcome: {'reached': n, 'collision': n, ...}");
  py::class_<Result>(m, (prefix + "SimulationResult").c_str(), "ghpf.simulate's answer.")
      .def_property_readonly(
          "policy", [](Result& s) -> Agent& { return s.result.policy; },
          py::return_value_policy::reference_internal, "the agent that follows u = -grad V")
      .def_property_readonly(
          "replays",
          [](py::object self) { return list_of(self.cast<Result&>().result.replays, self); },
          "list of AgentSummary, the fixed-path agents in `ghpf simulate`'s order")
      .def_property_readonly(
          "success_rate",
          [](const Result& s) {
            py::dict d;
            d[py::str(s.result.policy.name)] = s.result.policy.success_rate;
            for (const Agent& a : s.result.replays) d[py::str(a.name)] = a.success_rate;
            return d;
          },
          "{agent name: success rate}, as `ghpf simulate --json`")
      .def_property_readonly(
          "plan", [](Result& s) -> BasicPlanResult<D>& { return s.plan; },
          py::return_value_policy::reference_internal,
          "the GHPF plan: its potential drives the policy agent, its path is 'ghpf-*'")
      .def_property_readonly(
          "dt", [](const Result& s) { return s.result.dt; }, "s, as used")
      .def_property_readonly(
          "time_limit", [](const Result& s) { return s.result.time_limit; }, "s, as used")
      .def_property_readonly(
          "goal_radius", [](const Result& s) { return s.result.goal_radius; }, "m, as used")
      .def_property_readonly(
          "lookahead", [](const Result& s) { return s.result.lookahead; }, "m, as used")
      .def("__repr__", [](const Result& s) {
        std::ostringstream o;
        o << "<ghpf." << (D == 2 ? "" : "Volume") << "SimulationResult "
          << s.result.policy.trials.size() << " trials, policy " << s.result.policy.success_rate;
        for (const Agent& a : s.result.replays) o << ", " << a.name << ' ' << a.success_rate;
        o << '>';
        return o.str();
      });
}

}  // namespace

void bind_simulate(py::module_& m) {
  bind_types<2>(m, "");
  bind_types<3>(m, "Volume");
  const PotentialOptions pd;
  const SimulateOptions sd;
  m.def("simulate", &simulate_py, py::arg("p"), py::arg("start"), py::arg("goal"), py::kw_only(),
        py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
        py::arg("gamma") = pd.gamma, py::arg("floor") = pd.floor, py::arg("solver") = pd.solver,
        py::arg("tol") = pd.solver_params.rel_tol, py::arg("abs_tol") = pd.solver_params.abs_tol,
        py::arg("max_iter") = pd.solver_params.max_iterations, py::arg("trials") = sd.trials,
        py::arg("seed") = sd.seed, py::arg("speed") = sd.speed, py::arg("dt") = sd.dt,
        py::arg("kick_size") = sd.kick_size, py::arg("kick_rate") = sd.kick_rate,
        py::arg("kick_per") = "metre", py::arg("walls") = "solid",
        py::arg("time_limit") = sd.time_limit, py::arg("goal_radius") = sd.goal_radius,
        py::arg("lookahead") = sd.lookahead, py::arg("replay") = "both", py::arg("astar") = false,
        py::arg("drift") = py::none(), py::arg("recorded_trials") = sd.recorded_trials,
        py::arg("progress") = py::none(),
        py::arg("objective") = std::string(objective_name(pd.objective)),
        py::arg("epsilon") = pd.epsilon_cells,
        R"(As `ghpf simulate` (docs/simulate.md): plans with the GHPF (the options of plan:
p, start, goal in (x, y) world metres, gamma, floor, solver, tol, abs_tol, max_iter, objective,
epsilon), then runs
`trials` trials of the policy agent (following u = -grad V from wherever it is) and of agents
that replay fixed paths without replanning, all under the same seeded disturbances. Returns a
SimulationResult: .policy and .replays (AgentSummary: success_rate, mean_time s, mean_deviation
m, max_deviation m, mean_risk m, outcomes, trials), .success_rate, .plan.

trials: per agent; seed: trial k's kicks come from (seed, k) only, so a seed repeats a run.
speed: the agents' own speed, m/s. dt: control step, s (0 = a quarter cell at speed).
kick_size: metres each kick moves the agent; kick_rate: mean kicks per metre travelled
  (kick_per='metre') or per second (kick_per='second'), a Poisson process.
walls: 'solid' (being in a P = 0 cell fails) or 'soft' (a kick may throw the agent inside).
time_limit: s (0 = 4 x the GHPF path length / speed + 10 s); goal_radius: m (0 = one cell);
  lookahead: m, of the path trackers (0 = two cells).
replay: 'track' (pure pursuit back to the path), 'open-loop' (the planned motion as it is),
  'both' (default, as the CLI) or 'none'; astar: also replay the A* path.
drift: None or an (ny, nx, 2) array of (east, north) m/s on p's grid, added to every agent's
  velocity (a disturbance; the plan does not see it).
recorded_trials: keep TrialResult.trajectory for the first this many trials.
A volume (a ghpf.Volume or a 3D array, origin (x, y, z)): start and goal (x, y, z), drift
  (nz, ny, nx, 3) of (east, north, up) m/s, kicks uniform over the sphere, voxels for cells;
  a VolumeSimulationResult (trajectories (N, 3)). astar=True is a UsageError there (no 3D A*).
The GIL is released; Ctrl-C stops the plan or between trials (KeyboardInterrupt).
Raises UsageError (bad option, named), InvalidMapError, InvalidProblemError, NoPathError.)");
}

}  // namespace ghpf::python
