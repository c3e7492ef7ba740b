// SPDX-License-Identifier: Apache-2.0
#include "ghpf/plan/drift_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "ghpf/elapsed.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/solver/solver.hpp"
#include "ghpf/solver/stencil.hpp"
#include "plan/anderson_mixing.hpp"

namespace ghpf {

namespace {

using ghpf::detail::seconds_since;

// Below this fraction of the typical size a gradient or a drift has no direction worth trusting.
constexpr double kRelativeEps = 1e-3;
constexpr double kMinDamping = 1.0 / 64;
constexpr double kDampingGrowth = 1.5;

void check_options(const DriftOptions& o) {
  // Eq. (16)-(17) reshape the harmonic field's conductivity; the screened field of the risk
  // objective is another equation, and what a drift should do to it is not defined.
  if (o.potential.objective != Objective::kHarmonic) {
    throw Error(ErrorCode::kUsage, "drift: the drift planner solves eq. 16 (objective harmonic)");
  }
  // Eq. (16)-(17) multiply P by the utility; what P^gamma should mean there is not defined.
  if (o.potential.gamma != 1.0) {
    throw Error(ErrorCode::kUsage, "drift: gamma must be 1 (the drift planner solves eq. 16 on P)");
  }
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  if (!(o.min_utility > 0.0 && o.min_utility <= 1.0)) {
    throw Error(ErrorCode::kUsage, "drift: min_utility must lie in (0, 1]");
  }
  if (!(o.damping > 0.0 && o.damping <= 1.0)) {
    throw Error(ErrorCode::kUsage, "drift: damping must lie in (0, 1]");
  }
  if (!(o.residual_tol > 0.0) || !(o.change_tol > 0.0) || !in(o.forcing, 0.0, 1.0) ||
      o.max_outer < 0 || o.anderson_depth < 0) {
    throw Error(ErrorCode::kUsage,
                "drift: tolerances must be positive, forcing in [0, 1], max_outer and "
                "anderson_depth >= 0");
  }
}

template <int D>
std::string extents_text(const Geometry<D>& g) {
  std::string text;
  for (int axis = 0; axis < D; ++axis) {
    text += (axis > 0 ? " x " : "") + std::to_string(g.extent(axis));
  }
  return text;
}

template <int D>
void check_grid(const Fitness<D>& p, const BasicDriftField<D>& drift) {
  const Geometry<D>& a = p.geometry();
  const Geometry<D>& b = drift.geometry();
  bool same = drift.size() == p.size();
  for (int axis = 0; axis < D; ++axis) same = same && a.extent(axis) == b.extent(axis);
  if (!same) {
    throw Error(ErrorCode::kUsage, "drift: the drift grid " + extents_text(b) +
                                       " does not match the " + kGridWord<D> + " grid " +
                                       extents_text(a));
  }
  validate_drift(drift);
}

// P_map * utility, the floor of the inner solves applied as solve_potential would: obstacles
// (P_map = 0) stay at 0, the set O of eq. (17).
template <int D>
Fitness<D> effective_fitness(const Fitness<D>& p, const Field<double, D>& utility, double floor) {
  Fitness<D> out(p.geometry());
  for (std::size_t c = 0; c < p.size(); ++c) {
    out.storage()[c] = std::max(p.storage()[c] * utility.storage()[c], floor);
  }
  return out;
}

double relative_residual(const AssembledSystem& sys, std::span<const double> x,
                         std::vector<double>& scratch) {
  residual(sys.system, sys.rhs, x, scratch);
  const double b = norm_unknowns(sys.system, sys.rhs);
  const double r = norm_unknowns(sys.system, scratch);
  return b > 0.0 ? r / b : r;
}

// The iterate as a Potential, for PolicyField: V = 1 off the admissible set, as solve_potential.
template <int D>
void store_iterate(const std::vector<double>& x, const std::vector<std::uint8_t>& unknown,
                   BasicPotential<D>& target) {
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (unknown[c]) target.v.storage()[c] = x[c];
  }
}

[[noreturn]] void not_converged(const DriftReport& r, const DriftOptions& o) {
  std::ostringstream msg;
  msg << "drift iteration did not converge: relative residual " << r.residual << ", change in V "
      << r.change << " after " << r.outer_iterations << " outer iterations (tolerances "
      << o.residual_tol << ", " << o.change_tol << ")";
  throw Error(ErrorCode::kNotConverged, msg.str());
}

}  // namespace

template <int D>
double drift_utility(const Vec<D>& u, const std::type_identity_t<Vec<D>>& psi, double u_eps,
                     double psi_eps, double min_utility) {
  const double denominator =
      std::sqrt(dot(u, u) + u_eps * u_eps) * std::sqrt(dot(psi, psi) + psi_eps * psi_eps);
  // Both zero (no eps): no direction at all, the neutral cos Theta = 0.
  const double cos_theta =
      denominator > 0.0 ? std::clamp(dot(u, psi) / denominator, -1.0, 1.0) : 0.0;
  return min_utility + (1.0 - min_utility) * 0.5 * (1.0 + cos_theta);
}

template <int D>
Field<double, D> drift_utility_field(const BasicPotential<D>& potential,
                                     const BasicDriftField<D>& drift, double min_utility) {
  const Field<Vec<D>, D> u = Policy<D>(potential).at_cell_centres();
  const auto& state = potential.state.storage();
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t c = 0; c < u.size(); ++c) {
    if (!is_admissible(state[c])) continue;
    sum += norm(u.storage()[c]);
    ++count;
  }
  const double u_eps = count > 0 ? kRelativeEps * sum / static_cast<double>(count) : 0.0;
  const double psi_eps = kRelativeEps * max_speed(drift);
  Field<double, D> utility(potential.v.geometry(), 0.0);
  for (std::size_t c = 0; c < u.size(); ++c) {
    if (!is_admissible(state[c])) continue;
    utility.storage()[c] =
        drift_utility(u.storage()[c], drift.storage()[c], u_eps, psi_eps, min_utility);
  }
  return utility;
}

template <int D>
BasicDriftPotential<D> solve_drift_potential(
    const Fitness<D>& p, std::type_identity_t<Index<D>> start, std::type_identity_t<Index<D>> goal,
    const BasicDriftField<D>& drift, const DriftOptions& options, const SolveControl& control,
    const DriftProgress& on_iterate) {
  check_options(options);
  check_grid(p, drift);
  BasicDriftPotential<D> out;
  out.blind = solve_potential(p, start, goal, options.potential, control);
  DriftReport& report = out.report;
  report.linear_solves = 1;
  report.linear_iterations = out.blind.report.iterations;

  // The connectivity, hence the unknowns, never changes: utility > 0 wherever P_map > 0.
  BasicPotential<D> current = out.blind;
  std::unique_ptr<LinearSolver> solver = make_solver(options.potential.solver);
  SolverParams inner = options.potential.solver_params;
  std::vector<double> x = current.v.storage();
  std::vector<double> y;
  std::vector<double> scratch(x.size());
  double omega = options.damping;
  // The mask of unknowns (the active cells, as assemble_system marks them) is fixed by the
  // connectivity, which never changes (see above). Read off the roles: a volume's blind field
  // keeps no faces to assemble from.
  std::vector<std::uint8_t> unknown(x.size());
  for (std::size_t c = 0; c < x.size(); ++c) {
    unknown[c] = current.state.storage()[c] == CellState::kActive;
  }
  detail::AndersonMixing mixing(static_cast<std::size_t>(options.anderson_depth), unknown);
  double previous_residual = std::numeric_limits<double>::infinity();

  for (int k = 0;; ++k) {
    out.utility = drift_utility_field(current, drift, options.min_utility);
    current.faces = face_conductances(effective_fitness(p, out.utility, options.potential.floor));
    const AssembledSystem sys = assemble_system(current.faces, current.state);
    report.residual = relative_residual(sys, x, scratch);
    report.outer_iterations = k;
    DriftIterate step{k, report.residual, k == 0 ? 0.0 : report.change, omega, 0};
    if (report.residual <= options.residual_tol &&
        (k == 0 || report.change <= options.change_tol)) {
      report.converged = true;
      report.history.push_back(step);
      if (on_iterate) on_iterate(step);
      break;
    }
    if (k == options.max_outer) {
      report.history.push_back(step);
      not_converged(report, options);
    }
    // A residual that grows means the step overshot: relax harder; one that falls, less.
    if (report.residual > previous_residual) {
      mixing.reset();
      omega = std::max(kMinDamping, 0.5 * omega);
    } else if (k > 0) {
      omega = std::min(1.0, kDampingGrowth * omega);
    }
    previous_residual = report.residual;
    step.damping = omega;

    inner.rel_tol =
        std::max(options.potential.solver_params.rel_tol, options.forcing * report.residual);
    y = x;
    const SolveReport linear = solver->solve(sys.system, sys.rhs, y, inner, control);
    ++report.linear_solves;
    report.linear_iterations += linear.iterations;
    step.linear_iterations = linear.iterations;
    current.report = linear;
    if (!linear.converged) {
      std::ostringstream msg;
      msg << "solver " << linear.solver << " did not converge inside the drift iteration " << k + 1
          << ": relative residual " << linear.relative_residual << " after " << linear.iterations
          << " iterations (tolerance " << inner.rel_tol << ")";
      throw Error(ErrorCode::kNotConverged, msg.str());
    }
    const std::vector<double> previous = x;
    mixing.step(x, y, omega);
    double change = 0.0;
    for (std::size_t c = 0; c < x.size(); ++c) {
      if (unknown[c]) change = std::max(change, std::fabs(x[c] - previous[c]));
    }
    report.change = change;
    store_iterate(x, unknown, current);
    report.history.push_back(step);
    if (on_iterate) on_iterate(step);
  }
  out.potential = std::move(current);
  return out;
}

template <int D>
BasicDriftPlanResult<D> plan_with_drift(const Fitness<D>& p,
                                        const std::type_identity_t<Vec<D>>& start,
                                        const std::type_identity_t<Vec<D>>& goal,
                                        const BasicDriftField<D>& drift,
                                        const DriftOptions& options, const TraceOptions& trace,
                                        const SolveControl& control,
                                        const DriftProgress& on_iterate) {
  if (trace.fan != 0) {
    // The drift-aware plan is compared with the drift-blind one streamline for streamline.
    throw Error(ErrorCode::kUsage,
                "the drift planner traces the start's streamline: fan must be 0");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Index<D> start_cell = locate(p.geometry(), start, "start");
  const Index<D> goal_cell = locate(p.geometry(), goal, "goal");
  BasicDriftPotential<D> solved =
      solve_drift_potential(p, start_cell, goal_cell, drift, options, control, on_iterate);
  const double solve_seconds = seconds_since(t0);
  BasicDriftPlanResult<D> r;
  auto trace_one = [&](BasicPotential<D>&& potential, BasicPlanResult<D>& into) {
    const auto t1 = std::chrono::steady_clock::now();
    into.potential = std::move(potential);
    const Policy<D> policy(into.potential);
    into.path = trace_path(into.potential, policy, start, goal, trace);
    into.metrics = evaluate_path(p, into.path.points);
    into.times.trace = seconds_since(t1);
  };
  trace_one(std::move(solved.potential), r.aware);
  trace_one(std::move(solved.blind), r.blind);
  r.aware.times.solve = solve_seconds;
  r.aware.times.total = seconds_since(t0);
  r.blind.times.solve =
      r.blind.potential.report.setup_seconds + r.blind.potential.report.solve_seconds;
  r.blind.times.total = r.blind.times.solve + r.blind.times.trace;
  r.utility = std::move(solved.utility);
  r.report = std::move(solved.report);
  return r;
}

// The two dimensions ghpf plans in; one list, so that 2D and 3D cannot drift apart.
#define GHPF_INSTANTIATE_DRIFT_PLANNER(D)                                                    \
  template double drift_utility<D>(const Vec<D>&, const Vec<D>&, double, double, double);    \
  template Field<double, D> drift_utility_field<D>(const BasicPotential<D>&,                 \
                                                   const BasicDriftField<D>&, double);       \
  template BasicDriftPotential<D> solve_drift_potential<D>(                                  \
      const Fitness<D>&, Index<D>, Index<D>, const BasicDriftField<D>&, const DriftOptions&, \
      const SolveControl&, const DriftProgress&);                                            \
  template BasicDriftPlanResult<D> plan_with_drift<D>(                                       \
      const Fitness<D>&, const Vec<D>&, const Vec<D>&, const BasicDriftField<D>&,            \
      const DriftOptions&, const TraceOptions&, const SolveControl&, const DriftProgress&);
GHPF_INSTANTIATE_DRIFT_PLANNER(2)
GHPF_INSTANTIATE_DRIFT_PLANNER(3)
#undef GHPF_INSTANTIATE_DRIFT_PLANNER

}  // namespace ghpf
