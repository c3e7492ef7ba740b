// SPDX-License-Identifier: Apache-2.0
#include "drift_plan.hpp"
#include "report_format.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;

bool is_generator(const std::string& spec) {
  for (const char* head : {"uniform:", "vortex:", "random:"}) {
    if (spec.rfind(head, 0) == 0) return true;
  }
  return false;
}

std::vector<double> parse_numbers(const std::string& text, const char* option, std::size_t n) {
  std::vector<double> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string piece = text.substr(begin, end - begin);
    char* stop = nullptr;
    const double v = std::strtod(piece.c_str(), &stop);
    if (piece.empty() || stop == nullptr || *stop != '\0' || !std::isfinite(v)) {
      out.clear();
      break;
    }
    out.push_back(v);
    begin = end + 1;
  }
  if (out.size() != n) {
    throw Error(ErrorCode::kUsage, std::string(option) + ": expected " + std::to_string(n) +
                                       " comma-separated numbers, got '" + text + "'");
  }
  return out;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

template <int D>
void append_profile(std::string& csv, const char* which,
                    const std::vector<BasicDriftSample<D>>& p) {
  for (const BasicDriftSample<D>& s : p) {
    csv += std::string(which) + "," + csv_number(s.s);
    for (int axis = 0; axis < D; ++axis) csv += "," + csv_number(s.position[axis]);
    csv += "," + csv_number(s.heading) + "," + csv_number(s.drift_angle) + "," +
           csv_number(s.difference) + "," + csv_number(s.drift_speed) + "\n";
  }
}

Json path_json(const DriftPathMetrics& m, const TraverseCost& c, const PathMetrics& path) {
  return {{"length_m", number(path.length)},
          {"harvesting_fraction", number(m.harvesting_fraction)},
          {"cost_u_m", number(m.cost_u)},
          {"cost_u_per_m", number(m.length > 0.0 ? m.cost_u / m.length : 0.0)},
          {"mean_abs_difference_rad", number(m.mean_abs_difference)},
          {"time_s", number(c.time_s)},
          {"energy_j", number(c.energy_j)},
          {"still_time_s", number(c.still_time_s)},
          {"feasible", c.feasible},
          {"infeasible_length_m", number(c.infeasible_length)}};
}

}  // namespace

void add_drift_options(CLI::App& cmd, DriftArgs& a) {
  auto* drift = cmd.add_option("--drift", a.spec,
                               "Drift field: D.npy, U.npy,V.npy, D.csv, D.nc, uniform:U,V, "
                               "vortex:ccw|cw[:S], random:SEED[:L]")
                    ->check(kNotEmpty)
                    ->type_name("SPEC");
  cmd.add_option("--drift-out", a.out_file, "Write the drift used, on the map grid (.npy)")
      ->type_name("D.npy")
      ->needs(drift);
  cmd.add_option("--drift-profile", a.profile_file,
                 "Write heading - drift angle along both paths (.csv)")
      ->type_name("P.csv")
      ->needs(drift);
  cmd.add_option("--drift-vars", a.variables, "NetCDF east,north variable names")
      ->type_name("U,V")
      ->needs(drift);
  cmd.add_option("--drift-time", a.time_index, "NetCDF index along the leading (time) dimension")
      ->check(kCount)
      ->capture_default_str()
      ->type_name("K")
      ->needs(drift);
  cmd.add_option("--drift-region", a.region, "Lon/lat box the map spans, degrees")
      ->type_name("LON0,LAT0,LON1,LAT1")
      ->needs(drift);
  cmd.add_option("--drift-min-utility", a.min_utility,
                 "Smallest drift utility (eq. 15 mapped onto [m, 1])")
      ->check(CLI::Range(1e-3, 1.0))
      ->capture_default_str()
      ->type_name("M")
      ->needs(drift);
  cmd.add_option("--drift-tol", a.tolerance, "Relative residual of eq. (17) to reach")
      ->check(CLI::Range(1e-12, 1e-1))
      ->capture_default_str()
      ->needs(drift);
  cmd.add_option("--drift-max-iter", a.max_outer, "Outer iterations before giving up (exit 9)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str()
      ->type_name("N")
      ->needs(drift);
  cmd.add_option("--vehicle-speed", a.vehicle_speed, "Own speed through the medium, m/s")
      ->check(CLI::Range(1e-6, 1e6))
      ->capture_default_str()
      ->needs(drift);
  cmd.add_option("--vehicle-drag", a.vehicle_drag, "rho C_d A / 2, kg/m: power = drag speed^3")
      ->check(CLI::Range(0.0, 1e12))
      ->capture_default_str()
      ->needs(drift);
  cmd.add_flag("--policy-arrows", a.policy_arrows,
               "Draw policy arrows instead of drift arrows in the picture")
      ->needs(drift);
}

std::vector<NamedFile> drift_output_files(const DriftArgs& a) {
  std::vector<NamedFile> files;
  if (!a.out_file.empty()) {
    files.push_back({"--drift-out", a.out_file});
    files.push_back({"--drift-out (sidecar)", io::sidecar_path(a.out_file)});
  }
  if (!a.profile_file.empty()) files.push_back({"--drift-profile", a.profile_file});
  return files;
}

std::vector<NamedFile> drift_input_files(const DriftArgs& a) {
  std::vector<NamedFile> files;
  if (!a.given()) return files;
  const std::string& spec = a.spec;
  const std::string head = spec.substr(0, spec.find(':'));
  if (spec.find(':') != std::string::npos &&
      (head == "uniform" || head == "vortex" || head == "random")) {
    return files;  // a generator reads nothing
  }
  const auto comma = spec.find(',');
  std::vector<fs::path> named;
  if (comma == std::string::npos) {
    named.emplace_back(spec);
  } else {
    named.emplace_back(spec.substr(0, comma));
    named.emplace_back(spec.substr(comma + 1));
  }
  for (const fs::path& file : named) {
    files.push_back({"--drift", file});
    if (lower_extension(file) == ".npy")
      files.push_back({"--drift (sidecar)", io::sidecar_path(file)});
  }
  return files;
}

template <int D>
io::DriftLoadOptions check_drift_request(const DriftArgs& a) {
  io::DriftLoadOptions load;
  if (!a.given()) return load;
  if (!a.out_file.empty()) check_output_file(a.out_file, "--drift-out", {".npy"});
  if (!a.profile_file.empty()) check_output_file(a.profile_file, "--drift-profile", {".csv"});
  if (!a.variables.empty()) {
    const std::size_t comma = a.variables.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == a.variables.size() ||
        a.variables.find(',', comma + 1) != std::string::npos) {
      throw Error(ErrorCode::kUsage,
                  "--drift-vars: expected U,V (two variable names), got '" + a.variables + "'");
    }
    load.u_variable = a.variables.substr(0, comma);
    load.v_variable = a.variables.substr(comma + 1);
  }
  load.time_index = static_cast<std::size_t>(a.time_index);
  if (!a.region.empty()) {
    const std::vector<double> r = parse_numbers(a.region, "--drift-region", 4);
    if (!(r[2] > r[0]) || !(r[3] > r[1]) || r[1] < -90.0 || r[3] > 90.0) {
      throw Error(ErrorCode::kUsage,
                  "--drift-region: expected LON0,LAT0,LON1,LAT1 with LON1 > LON0, LAT1 > LAT0, "
                  "latitudes in [-90, 90], got '" +
                      a.region + "'");
    }
    load.region = std::array<double, 4>{r[0], r[1], r[2], r[3]};
  }
  // A generator's syntax can be checked now, on a tiny grid, before the map is read.
  if (is_generator(a.spec)) {
    Geometry<D> tiny;
    tiny.nx = tiny.ny = 2;
    if constexpr (D == 3) tiny.nz = 2;
    io::load_drift(a.spec, tiny, load);
  }
  return load;
}

template <int D>
BasicPlanResult<D> plan_with_drift_args(const DriftArgs& a, const io::DriftLoadOptions& load,
                                        const Fitness<D>& p, const Vec<D>& start,
                                        const Vec<D>& goal, const PlanOptions& options,
                                        const SolveControl& control, ProgressReporter& progress,
                                        BasicDriftOutcome<D>& out) {
  out.drift = io::load_drift(a.spec, p.geometry(), load);
  DriftOptions drift_options;
  drift_options.potential = options.potential;
  drift_options.min_utility = a.min_utility;
  drift_options.residual_tol = a.tolerance;
  drift_options.max_outer = a.max_outer;
  out.min_utility = a.min_utility;
  const DriftProgress on_iterate = [&progress](const DriftIterate& step) {
    progress.drift_iteration(step.iteration, step.residual, step.change);
  };
  BasicDriftPlanResult<D> r = plan_with_drift(p, start, goal, out.drift.field, drift_options,
                                              options.trace, control, on_iterate);
  out.blind = std::move(r.blind);
  out.report = std::move(r.report);
  out.utility = std::move(r.utility);
  out.vehicle = {a.vehicle_speed, a.vehicle_drag};
  out.aware_profile = drift_profile<D>(out.drift.field, r.aware.path.points);
  out.blind_profile = drift_profile<D>(out.drift.field, out.blind.path.points);
  out.aware_metrics = evaluate_drift(out.aware_profile);
  out.blind_metrics = evaluate_drift(out.blind_profile);
  out.aware_cost = traverse(out.aware_profile, out.vehicle);
  out.blind_cost = traverse(out.blind_profile, out.vehicle);
  // The summary's solver numbers describe the whole drift solve: every linear iteration, and the
  // residual of eq. (17) the iteration reached (docs/cli.md).
  SolveReport& solve = r.aware.potential.report;
  solve.iterations = out.report.linear_iterations;
  solve.relative_residual = out.report.residual;
  solve.converged = out.report.converged;
  return std::move(r.aware);
}

template <int D>
void write_drift_outputs(const DriftArgs& a, const BasicDriftOutcome<D>& d,
                         std::vector<std::pair<std::string, std::string>>& written) {
  if (!a.out_file.empty()) {
    io::write_drift_npy(a.out_file, d.drift.field);
    written.emplace_back("drift", a.out_file);
    written.emplace_back("drift_sidecar", io::sidecar_path(a.out_file).string());
  }
  if (!a.profile_file.empty()) {
    // In a volume heading and drift angle are of the horizontal parts, the difference is the
    // angle in space (docs/drift.md, "In 3D").
    std::string csv = D == 2 ? "path,s_m,x_m,y_m," : "path,s_m,x_m,y_m,z_m,";
    csv += "heading_rad,drift_rad,difference_rad,drift_speed_mps\n";
    append_profile(csv, "aware", d.aware_profile);
    append_profile(csv, "blind", d.blind_profile);
    io::write_file_atomically(a.profile_file, csv);
    written.emplace_back("drift_profile", a.profile_file);
  }
}

template <int D>
Json drift_json(const BasicDriftOutcome<D>& d) {
  Json history = Json::array();
  for (const DriftIterate& s : d.report.history) {
    history.push_back({{"iteration", s.iteration},
                       {"residual", number(s.residual)},
                       {"change", number(s.change)},
                       {"damping", s.damping},
                       {"linear_iterations", s.linear_iterations}});
  }
  return {{"source", d.drift.description},
          {"kind", d.drift.kind},
          {"max_speed_mps", max_speed(d.drift.field)},
          {"min_utility", d.min_utility},
          {"outer_iterations", d.report.outer_iterations},
          {"residual", number(d.report.residual)},
          {"change", number(d.report.change)},
          {"converged", d.report.converged},
          {"linear_solves", d.report.linear_solves},
          {"linear_iterations", d.report.linear_iterations},
          {"history", history},
          {"vehicle", {{"speed_mps", d.vehicle.speed}, {"drag_kg_per_m", d.vehicle.drag}}},
          {"aware", path_json(d.aware_metrics, d.aware_cost, PathMetrics{d.aware_metrics.length})},
          {"blind", path_json(d.blind_metrics, d.blind_cost, d.blind.metrics)}};
}

template <int D>
std::string drift_summary(const BasicDriftOutcome<D>& d) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                ", drift: %d outer iterations, residual %.1e, harvesting %.2f (blind %.2f), "
                "U/length %.3f (blind %.3f), time %.4g s (blind %.4g s) at %.3g m/s",
                d.report.outer_iterations, d.report.residual, d.aware_metrics.harvesting_fraction,
                d.blind_metrics.harvesting_fraction,
                d.aware_metrics.length > 0 ? d.aware_metrics.cost_u / d.aware_metrics.length : 0.0,
                d.blind_metrics.length > 0 ? d.blind_metrics.cost_u / d.blind_metrics.length : 0.0,
                d.aware_cost.time_s, d.blind_cost.time_s, d.vehicle.speed);
  return buf;
}

template io::DriftLoadOptions check_drift_request<2>(const DriftArgs&);
template io::DriftLoadOptions check_drift_request<3>(const DriftArgs&);
template BasicPlanResult<2> plan_with_drift_args<2>(const DriftArgs&, const io::DriftLoadOptions&,
                                                    const Fitness<2>&, const Vec<2>&, const Vec<2>&,
                                                    const PlanOptions&, const SolveControl&,
                                                    ProgressReporter&, BasicDriftOutcome<2>&);
template BasicPlanResult<3> plan_with_drift_args<3>(const DriftArgs&, const io::DriftLoadOptions&,
                                                    const Fitness<3>&, const Vec<3>&, const Vec<3>&,
                                                    const PlanOptions&, const SolveControl&,
                                                    ProgressReporter&, BasicDriftOutcome<3>&);
template void write_drift_outputs<2>(const DriftArgs&, const BasicDriftOutcome<2>&,
                                     std::vector<std::pair<std::string, std::string>>&);
template void write_drift_outputs<3>(const DriftArgs&, const BasicDriftOutcome<3>&,
                                     std::vector<std::pair<std::string, std::string>>&);
template Json drift_json<2>(const BasicDriftOutcome<2>&);
template Json drift_json<3>(const BasicDriftOutcome<3>&);
template std::string drift_summary<2>(const BasicDriftOutcome<2>&);
template std::string drift_summary<3>(const BasicDriftOutcome<3>&);

}  // namespace ghpf::cli
