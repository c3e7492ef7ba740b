// SPDX-License-Identifier: Apache-2.0
// Keyword options of solve/plan/plan_drift, checked, as the library's option structs.
#pragma once

#include <string>

#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::python {

/// Error(kUsage) unless value is a finite number > 0; the message names the keyword.
void require_positive(double value, const char* name);

/// floor, solver, tol, abs_tol, max_iter: checked (an unknown solver fails before any work).
/// gamma (sigma = P^gamma) is 1 unless given: drift and volume solves take no gamma.
PotentialOptions potential_options(double floor, const std::string& solver, double tol,
                                   double abs_tol, int max_iter, double gamma = 1.0);

/// Sets options.objective from 'harmonic' / 'risk' and options.epsilon_cells (cells, 0 =
/// default), Error(kUsage) naming the keyword for anything else or for a combination the risk
/// objective does not take (check_risk_options).
void set_objective(PotentialOptions& options, const std::string& objective, double epsilon);

/// Sets options.risk_faces from 'mean' / 'fitted' / 'fitted9' (the risk objective's face
/// conductances, `ghpf plan --risk-faces`), after set_objective: Error(kUsage) naming the keyword
/// for anything else, or for a value other than 'mean' with the harmonic objective.
void set_risk_faces(PotentialOptions& options, const std::string& risk_faces);

/// The HPF setting of a name (neumann, neumann-inflow, dirichlet, biharmonic), or Error(kUsage)
/// naming the `setting` keyword.
HpfSetting setting_from(const std::string& name);

/// The tracer's step_cells, min_step_cells, stall_cells, goal_radius_cells, all > 0.
TraceOptions trace_options(double step_cells, double min_step_cells, double stall_cells,
                           double goal_radius_cells);

/// The keywords of solve and solve_volume as PotentialOptions, checked in that order: the
/// solve's (potential_options), setting, objective and epsilon.
PotentialOptions solve_options(const std::string& setting, double gamma, double floor,
                               const std::string& solver, double tol, double abs_tol, int max_iter,
                               const std::string& objective, double epsilon);

/// The keywords of plan, plan_volume and the planner sessions as PlanOptions, checked in that
/// order: the solve's (solve_options), then the tracer's.
PlanOptions plan_options(const std::string& setting, double gamma, double floor,
                         const std::string& solver, double tol, double abs_tol, int max_iter,
                         double step_cells, double min_step_cells, double stall_cells,
                         double goal_radius_cells, const std::string& objective, double epsilon);

}  // namespace ghpf::python
