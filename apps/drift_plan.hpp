// SPDX-License-Identifier: Apache-2.0
// `ghpf plan --drift SPEC`: the options, the drift-aware plan beside the drift-blind one, the
// measures and the extra outputs (docs/drift.md).
#pragma once

#include <filesystem>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "file_guard.hpp"
#include "ghpf/io/drift_io.hpp"
#include "ghpf/metrics/drift_metrics.hpp"
#include "ghpf/plan/drift_planner.hpp"
#include "ghpf/plan/planner.hpp"
#include "progress.hpp"

namespace ghpf::cli {

/// The drift options as typed; an empty `spec` means no drift (the plain planner).
struct DriftArgs {
  std::string spec;
  std::string out_file;      ///< --drift-out D.npy
  std::string profile_file;  ///< --drift-profile P.csv
  std::string variables;     ///< --drift-vars U,V
  std::string region;        ///< --drift-region LON0,LAT0,LON1,LAT1
  int time_index = 0;
  double min_utility = 0.2;
  double tolerance = 1e-6;
  int max_outer = 60;
  double vehicle_speed = 2.0;
  double vehicle_drag = 1.0;
  bool policy_arrows = false;
  bool given() const { return !spec.empty(); }
};

/// Registers the --drift* and --vehicle-* options on `plan`.
void add_drift_options(CLI::App& command, DriftArgs& args);

/// The files the drift options write (with the option naming each), for the collision check.
std::vector<NamedFile> drift_output_files(const DriftArgs& a);

/// The files a `--drift` SPEC reads (none for a generator), for the same check.
std::vector<NamedFile> drift_input_files(const DriftArgs& a);

/// Usage checks before any work: output extensions and folders, --drift-vars, --drift-region,
/// and a generator's syntax for a map (D = 2: uniform:U,V) or a volume (D = 3: uniform:U,V,W).
/// Returns the load options.
template <int D>
io::DriftLoadOptions check_drift_request(const DriftArgs& a);

/// Everything the drift run adds to a plan, on a map or in a volume.
template <int D>
struct BasicDriftOutcome {
  io::BasicLoadedDrift<D> drift;
  BasicPlanResult<D> blind;
  DriftReport report;
  Field<double, D> utility;
  double min_utility = 0.0;
  std::vector<BasicDriftSample<D>> aware_profile, blind_profile;
  DriftPathMetrics aware_metrics, blind_metrics;
  TraverseCost aware_cost, blind_cost;
  VehicleModel vehicle;
};
using DriftOutcome = BasicDriftOutcome<2>;

/// Loads the drift onto the map (volume) and plans with it, eq. (17); returns the drift-aware
/// plan and fills `out`.
template <int D>
BasicPlanResult<D> plan_with_drift_args(const DriftArgs& a, const io::DriftLoadOptions& load,
                                        const Fitness<D>& p, const Vec<D>& start,
                                        const Vec<D>& goal, const PlanOptions& options,
                                        const SolveControl& control, ProgressReporter& progress,
                                        BasicDriftOutcome<D>& out);

/// Writes --drift-out and --drift-profile; appends (kind, file) to `written`.
template <int D>
void write_drift_outputs(const DriftArgs& a, const BasicDriftOutcome<D>& d,
                         std::vector<std::pair<std::string, std::string>>& written);

/// The `drift` object of the --json summary (docs/cli.md).
template <int D>
nlohmann::ordered_json drift_json(const BasicDriftOutcome<D>& d);

/// ", drift: 7 outer iterations, residual 5.1e-07, harvesting 0.98 (blind 0.41), ..."
template <int D>
std::string drift_summary(const BasicDriftOutcome<D>& d);

}  // namespace ghpf::cli
