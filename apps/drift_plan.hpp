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
/// and a generator's syntax. Returns the load options.
io::DriftLoadOptions check_drift_request(const DriftArgs& a);

/// Everything the drift run adds to a plan.
struct DriftOutcome {
  io::LoadedDrift drift;
  PlanResult blind;
  DriftReport report;
  Field<double> utility;
  double min_utility = 0.0;
  std::vector<DriftSample> aware_profile, blind_profile;
  DriftPathMetrics aware_metrics, blind_metrics;
  TraverseCost aware_cost, blind_cost;
  VehicleModel vehicle;
};

/// Loads the drift onto the map and plans with it; returns the drift-aware plan and fills `out`.
PlanResult plan_with_drift_args(const DriftArgs& a, const io::DriftLoadOptions& load,
                                const FitnessMap& p, Vec2 start, Vec2 goal,
                                const PlanOptions& options, const SolveControl& control,
                                ProgressReporter& progress, DriftOutcome& out);

/// Writes --drift-out and --drift-profile; appends (kind, file) to `written`.
void write_drift_outputs(const DriftArgs& a, const DriftOutcome& d,
                         std::vector<std::pair<std::string, std::string>>& written);

/// The `drift` object of the --json summary (docs/cli.md).
nlohmann::ordered_json drift_json(const DriftOutcome& d);

/// ", drift: 7 outer iterations, residual 5.1e-07, harvesting 0.98 (blind 0.41), ..."
std::string drift_summary(const DriftOutcome& d);

}  // namespace ghpf::cli
