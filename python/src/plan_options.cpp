// SPDX-License-Identifier: Apache-2.0
#include "plan_options.hpp"

#include <cmath>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "ghpf/solver/solver.hpp"

namespace ghpf::python {

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(ErrorCode::kUsage,
                std::string(name) + " must be a positive number, got " + std::to_string(value));
  }
}

PotentialOptions potential_options(double floor, const std::string& solver, double tol,
                                   double abs_tol, int max_iter, double gamma) {
  // solve_potential checks gamma too; checked here so a bad one fails before any work (the
  // message is the library's, which `ghpf plan` prints after '--gamma: ').
  if (!(gamma >= 1.0 && gamma <= kMaxGamma)) {
    std::ostringstream msg;
    msg << "gamma must lie in [1, " << kMaxGamma << "], got " << gamma;
    throw Error(ErrorCode::kUsage, msg.str());
  }
  require_positive(tol, "tol");
  if (!(abs_tol >= 0.0) || !std::isfinite(abs_tol)) {
    throw Error(ErrorCode::kUsage, "abs_tol must be a number >= 0");
  }
  if (max_iter < 0) throw Error(ErrorCode::kUsage, "max_iter must be >= 0 (0 = solver default)");
  make_solver(solver);  // an unknown name fails here, before any work
  PotentialOptions o;
  o.gamma = gamma;
  o.floor = floor;  // solve_potential checks [0, 1]
  o.solver = solver;
  o.solver_params.rel_tol = tol;
  o.solver_params.abs_tol = abs_tol;
  o.solver_params.max_iterations = max_iter;
  return o;
}

void set_objective(PotentialOptions& options, const std::string& objective, double epsilon) {
  if (objective == "risk") {
    options.objective = Objective::kRisk;
  } else if (objective != "harmonic") {
    throw Error(ErrorCode::kUsage, "objective: unknown '" + objective + "' (harmonic, risk)");
  }
  options.epsilon_cells = epsilon;
  if (options.objective == Objective::kRisk) {
    check_risk_options(options);
  } else if (epsilon != 0.0) {
    throw Error(ErrorCode::kUsage, "epsilon is the risk objective's: give objective='risk'");
  }
}

void set_risk_faces(PotentialOptions& options, const std::string& risk_faces) {
  if (risk_faces == "fitted") {
    options.risk_faces = RiskFaces::kFitted;
  } else if (risk_faces == "fitted9") {
    options.risk_faces = RiskFaces::kFitted9;
  } else if (risk_faces == "mean") {
    options.risk_faces = RiskFaces::kMean;
  } else {
    throw Error(ErrorCode::kUsage,
                "risk_faces: unknown '" + risk_faces + "' (mean, fitted, fitted9)");
  }
  if (options.objective != Objective::kRisk && options.risk_faces != RiskFaces::kMean) {
    throw Error(ErrorCode::kUsage, "risk_faces is the risk objective's: give objective='risk'");
  }
}

HpfSetting setting_from(const std::string& name) {
  if (const auto setting = parse_hpf_setting(name)) return *setting;
  std::string names;
  for (const std::string& n : hpf_setting_names()) names += (names.empty() ? "" : ", ") + n;
  throw Error(ErrorCode::kUsage, "setting: unknown '" + name + "' (" + names + ")");
}

TraceOptions trace_options(double step_cells, double min_step_cells, double stall_cells,
                           double goal_radius_cells) {
  require_positive(step_cells, "step_cells");
  require_positive(min_step_cells, "min_step_cells");
  require_positive(stall_cells, "stall_cells");
  require_positive(goal_radius_cells, "goal_radius_cells");
  return {step_cells, min_step_cells, stall_cells, goal_radius_cells};
}

PotentialOptions solve_options(const std::string& setting, double gamma, double floor,
                               const std::string& solver, double tol, double abs_tol, int max_iter,
                               const std::string& objective, double epsilon) {
  PotentialOptions options = potential_options(floor, solver, tol, abs_tol, max_iter, gamma);
  options.setting = setting_from(setting);
  set_objective(options, objective, epsilon);
  return options;
}

PlanOptions plan_options(const std::string& setting, double gamma, double floor,
                         const std::string& solver, double tol, double abs_tol, int max_iter,
                         double step_cells, double min_step_cells, double stall_cells,
                         double goal_radius_cells, const std::string& objective, double epsilon) {
  PlanOptions options;
  options.potential =
      solve_options(setting, gamma, floor, solver, tol, abs_tol, max_iter, objective, epsilon);
  options.trace = trace_options(step_cells, min_step_cells, stall_cells, goal_radius_cells);
  return options;
}

}  // namespace ghpf::python
