// SPDX-License-Identifier: Apache-2.0
#include "bench_replan.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "file_guard.hpp"
#include "ghpf/baselines/dstar_lite.hpp"
#include "ghpf/elapsed.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/metrics/path_distance.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "ghpf/potential/hpf_setting.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

struct ReplanBench::Args : ProblemArgs, SolverArgs {
  std::string setting = "neumann";
  std::string change = "obstruct";  ///< obstruct, local, goal, start, mixed
  int changes = 20;
  int block = 19;  ///< side of the changed block, cells
  unsigned seed = 1;
  bool json = false;
  std::string jsonl_file;
};

namespace {

using Clock = std::chrono::steady_clock;

using ghpf::detail::seconds_since;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// One change of the sequence: the cells it sets (with their old values, to undo it), or a new
// start or goal.
struct Change {
  std::string kind;
  std::vector<CellIndex> cells;
  std::vector<double> values;
  std::vector<double> old_values;
  std::optional<Vec2> start;
  std::optional<Vec2> goal;
};

// The sequence's generator: seeded, so a run can be repeated exactly.
class ChangeMaker {
 public:
  ChangeMaker(const FitnessMap& original, int block, unsigned seed)
      : original_(original), block_(block), rng_(seed) {}

  Change make(const std::string& kind, const Planner& session, const std::vector<Vec2>& path) {
    Change c;
    c.kind = kind;
    const FitnessMap& p = session.map();
    const GridGeometry& g = p.geometry();
    const CellIndex start = *g.cell_at(*session.start());
    const CellIndex goal = *g.cell_at(*session.goal());
    // Each block change first gives the previous block back its original P, so the map stays
    // near the original and the sequence does not wall itself in.
    auto restore_previous = [&] {
      for (const CellIndex& cell : previous_) {
        c.cells.push_back(cell);
        c.values.push_back(original_[cell]);
      }
      previous_.clear();
    };
    auto add_block = [&](CellIndex centre, double value) {
      const int half = block_ / 2;
      for (int j = centre.j - half; j < centre.j - half + block_; ++j) {
        for (int i = centre.i - half; i < centre.i - half + block_; ++i) {
          const CellIndex cell{i, j};
          if (!g.contains(cell) || cell == start || cell == goal) continue;
          c.cells.push_back(cell);
          c.values.push_back(value);
          previous_.push_back(cell);
        }
      }
    };
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (kind == "obstruct") {
      // A wall dropped on the current path, between a fifth and four fifths of the way.
      restore_previous();
      if (!path.empty()) {
        const auto k =
            static_cast<std::size_t>((0.2 + 0.6 * u(rng_)) * static_cast<double>(path.size() - 1));
        if (const auto cell = g.cell_at(path[k])) add_block(*cell, 0.0);
      }
    } else if (kind == "local") {
      // A block anywhere: a wall (three times in ten) or new graded P.
      restore_previous();
      std::uniform_int_distribution<int> x(0, g.nx - 1);
      std::uniform_int_distribution<int> y(0, g.ny - 1);
      const double value = u(rng_) < 0.3 ? 0.0 : 0.05 + 0.95 * u(rng_);
      add_block({x(rng_), y(rng_)}, value);
    } else if (kind == "goal") {
      // The goal moves to an admissible cell within 25 cells.
      std::uniform_int_distribution<int> d(-25, 25);
      for (int attempt = 0; attempt < 100; ++attempt) {
        const CellIndex cell{goal.i + d(rng_), goal.j + d(rng_)};
        if (g.contains(cell) && p[cell] > 0.0 && cell != start) {
          c.goal = g.cell_center(cell);
          break;
        }
      }
    } else {
      // The robot advanced along its path by about five cells.
      if (path.size() > 2) {
        double run = 0.0;
        std::size_t k = 0;
        while (k + 1 < path.size() && run < 5.0 * g.resolution) {
          run += std::hypot(path[k + 1].x - path[k].x, path[k + 1].y - path[k].y);
          ++k;
        }
        if (k + 1 < path.size()) c.start = path[k];
      }
    }
    for (const CellIndex& cell : c.cells) c.old_values.push_back(p[cell]);
    return c;
  }

  // A change that failed is undone; its block is not the previous block any more.
  void forget_block() { previous_.clear(); }

 private:
  const FitnessMap& original_;
  int block_;
  std::mt19937 rng_;
  std::vector<CellIndex> previous_;
};

const std::vector<std::string> kChangeKinds{"obstruct", "local", "goal", "start", "mixed"};

}  // namespace

ReplanBench::ReplanBench(CLI::App& bench) : args_(std::make_unique<Args>()) {
  command_ = bench.add_subcommand(
      "replan", "A seeded sequence of changes: planner session against fresh plans and D* Lite");
  Args& a = *args_;
  add_map_options(*command_, a);
  add_problem_options(*command_, a);
  add_solver_options(*command_, a);
  command_->add_option("--setting", a.setting, "HPF setting (Fig. 7)")
      ->check(CLI::IsMember(hpf_setting_names()))
      ->capture_default_str()
      ->type_name("NAME");
  command_
      ->add_option("--change", a.change,
                   "obstruct (a wall on the path), local (a random block), goal (the goal "
                   "moves), start (the robot advances), mixed (all four in turn)")
      ->check(CLI::IsMember(kChangeKinds))
      ->capture_default_str()
      ->type_name("KIND");
  command_->add_option("--changes", a.changes, "Changes in the sequence")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str()
      ->type_name("N");
  command_->add_option("--block", a.block, "Side of a changed block, cells")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str()
      ->type_name("CELLS");
  command_->add_option("--seed", a.seed, "Seed of the change sequence")
      ->capture_default_str()
      ->type_name("S");
  command_->add_flag("--json", a.json, "Print the summary as one JSON object");
  command_->add_option("--jsonl", a.jsonl_file, "Write one JSON line per change")
      ->type_name("OUT.jsonl");
}

ReplanBench::~ReplanBench() = default;

bool ReplanBench::selected() const {
  return command_->parsed();
}

int ReplanBench::run(std::stop_token stop) const {
  const Args& a = *args_;
  if (!a.jsonl_file.empty()) {
    check_output_file(a.jsonl_file, "--jsonl", {".jsonl", ".ndjson"});
    check_no_overwrite(problem_input_files(a), {{"--jsonl", a.jsonl_file}});
  }
  const HpfSetting setting = *parse_hpf_setting(a.setting);
  check_problem_args(a, "bench replan");
  const LoadedProblem problem = load_problem(a);
  PlanOptions options = plan_options(a);
  options.potential.setting = setting;
  SolveControl control;
  control.stop = stop;
  const FitnessMap& original = problem.map.fitness;
  const GridGeometry& g = original.geometry();

  Planner session(original, options);
  session.set_start(problem.start.point);
  session.set_goal(problem.goal.point);
  auto t0 = Clock::now();
  session.plan(control);
  const double first_plan = seconds_since(t0);
  const int first_iterations = session.report().iterations;
  baselines::DStarLite dstar(original, problem.start.cell, problem.goal.cell);
  t0 = Clock::now();
  dstar.plan();
  const double dstar_first = seconds_since(t0);

  ChangeMaker maker(original, a.block, a.seed);
  std::vector<double> replan_s, fresh_s, dstar_s;
  std::vector<double> replan_iterations, fresh_iterations;
  double max_deviation = 0.0;
  int skipped = 0;
  nlohmann::ordered_json reuse_counts = nlohmann::ordered_json::object();
  std::vector<nlohmann::ordered_json> records;
  for (int step = 0; step < a.changes; ++step) {
    if (stop.stop_requested()) throw Error(ErrorCode::kCancelled, "bench replan: interrupted");
    const std::string kind =
        a.change == "mixed" ? kChangeKinds[static_cast<std::size_t>(step) % 4] : a.change;
    const Change change = maker.make(kind, session, session.last_result()->path.points);
    // The session: the change and the replan, timed together as a robot would run them.
    const std::optional<Vec2> old_start = session.start();
    const std::optional<Vec2> old_goal = session.goal();
    std::optional<BasicPlanResult<2>> replanned;
    t0 = Clock::now();
    try {
      if (!change.cells.empty()) session.update_cells(change.cells, change.values);
      if (change.start) session.set_start(*change.start);
      if (change.goal) session.set_goal(*change.goal);
      session.plan(control);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::kCancelled) throw;
      // The change cut the start from the goal (or walled one in): undone, and the next.
      if (!change.cells.empty()) session.update_cells(change.cells, change.old_values);
      session.set_start(*old_start);
      session.set_goal(*old_goal);
      maker.forget_block();
      ++skipped;
      continue;
    }
    const double replan = seconds_since(t0);
    const SessionReport report = session.report();
    // A fresh plan of the same problem.
    t0 = Clock::now();
    const PlanResult fresh =
        plan(session.map(), *session.start(), *session.goal(), options, control);
    const double fresh_time = seconds_since(t0);
    // D* Lite repairs its search for cell changes and a moved start; a new goal is a new search
    // (its values are costs to the goal).
    t0 = Clock::now();
    if (change.goal) {
      dstar = baselines::DStarLite(session.map(), *g.cell_at(*session.start()),
                                   *g.cell_at(*session.goal()));
    } else {
      std::vector<baselines::CellChange> cells;
      for (std::size_t k = 0; k < change.cells.size(); ++k) {
        cells.push_back({change.cells[k], change.values[k]});
      }
      dstar.update_cells(cells);
      if (change.start) dstar.move_start(*g.cell_at(*change.start));
    }
    const baselines::GridPath dpath = dstar.plan();
    const double dstar_time = seconds_since(t0);
    const double deviation =
        hausdorff_distance<2>(session.last_result()->path.points, fresh.path.points) / g.resolution;
    max_deviation = std::max(max_deviation, deviation);
    replan_s.push_back(replan);
    fresh_s.push_back(fresh_time);
    dstar_s.push_back(dstar_time);
    replan_iterations.push_back(report.iterations);
    fresh_iterations.push_back(fresh.potential.report.iterations);
    const std::string reuse(session_reuse_name(report.reuse));
    reuse_counts[reuse] = reuse_counts.value(reuse, 0) + 1;
    records.push_back({{"step", step},
                       {"change", kind},
                       {"cells", change.cells.size()},
                       {"reuse", reuse},
                       {"replan_s", replan},
                       {"replan_iterations", report.iterations},
                       {"replan_setup_s", report.setup_seconds},
                       {"fresh_s", fresh_time},
                       {"fresh_iterations", fresh.potential.report.iterations},
                       {"dstar_lite_s", dstar_time},
                       {"dstar_lite_expanded", dpath.expanded},
                       {"deviation_cells", deviation}});
  }
  if (!a.jsonl_file.empty()) {
    io::write_file_atomically(a.jsonl_file, [&](std::ostream& out) {
      for (const auto& r : records) out << r.dump() << '\n';
    });
  }
  const double replan_median = median(replan_s);
  const double fresh_median = median(fresh_s);
  const double dstar_median = median(dstar_s);
  nlohmann::ordered_json doc = {
      {"schema", "ghpf.bench_replan/1"},
      {"map", {{"file", a.map}, {"nx", g.nx}, {"ny", g.ny}, {"resolution", g.resolution}}},
      {"setting", a.setting},
      {"objective", a.objective},
      {"tolerance", a.tolerance},
      {"change", a.change},
      {"block", a.block},
      {"seed", a.seed},
      {"changes", replan_s.size()},
      {"skipped", skipped},
      {"first_plan_s", first_plan},
      {"first_iterations", first_iterations},
      {"dstar_lite_first_s", dstar_first},
      {"replan_median_s", replan_median},
      {"fresh_median_s", fresh_median},
      {"dstar_lite_median_s", dstar_median},
      {"fresh_over_replan", replan_median > 0.0 ? fresh_median / replan_median : 0.0},
      {"replan_iterations_median", median(replan_iterations)},
      {"fresh_iterations_median", median(fresh_iterations)},
      {"max_deviation_cells", max_deviation},
      {"reuse", reuse_counts}};
  if (!a.jsonl_file.empty()) doc["outputs"] = {{"jsonl", a.jsonl_file}};
  if (a.json) {
    std::cout << doc.dump() << '\n';
  } else {
    std::printf("replan %s on %d x %d: %zu changes (%d skipped: no path)\n", a.change.c_str(), g.nx,
                g.ny, replan_s.size(), skipped);
    std::printf("  session replan  median %.4f s  (%g iterations)\n", replan_median,
                median(replan_iterations));
    std::printf("  fresh plan      median %.4f s  (%g iterations)  %.2fx the replan\n",
                fresh_median, median(fresh_iterations),
                replan_median > 0.0 ? fresh_median / replan_median : 0.0);
    std::printf("  D* Lite repair  median %.4f s\n", dstar_median);
    std::printf("  replanned path vs fresh: max %.3g cells apart\n", max_deviation);
  }
  return 0;
}

}  // namespace ghpf::cli
