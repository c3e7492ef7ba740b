// SPDX-License-Identifier: Apache-2.0
#include "ghpf/potential.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "ghpf/validate.hpp"
#include "potential_detail.hpp"

namespace ghpf {

namespace detail {

std::string cell_text(CellIndex c) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + std::string here.
  std::string text(1, '(');
  text.append(std::to_string(c.i)).append(", ").append(std::to_string(c.j)).append(")");
  return text;
}

// Harmonic mean: the series conductance of two half cells, and exactly 0 if either is 0.
inline double harmonic_mean(double a, double b) {
  return (a > 0.0 && b > 0.0) ? 2.0 * a * b / (a + b) : 0.0;
}

void check_endpoint(const GridGeometry& g, const FitnessMap& p, CellIndex c, const char* what) {
  if (!g.contains(c)) {
    throw Error(ErrorCode::kInvalidProblem, std::string(what) + " cell " + cell_text(c) +
                                                " is outside the " + std::to_string(g.nx) + " x " +
                                                std::to_string(g.ny) + " map");
  }
  if (!(p[c] > 0.0)) {
    throw Error(ErrorCode::kInvalidProblem,
                std::string(what) + " cell " + cell_text(c) + " is forbidden (P = 0)");
  }
}

// Cells reachable from `from` through faces of positive conductance (4-connected).
std::vector<std::uint8_t> reachable(const GridGeometry& g, const FaceConductances& f,
                                    CellIndex from) {
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::deque<std::size_t> queue{g.index(from)};
  seen[g.index(from)] = 1;
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const std::size_t i = c % nx;
    auto visit = [&](std::size_t n, double conductance) {
      if (conductance > 0.0 && !seen[n]) {
        seen[n] = 1;
        queue.push_back(n);
      }
    };
    visit(c + 1, f.east[c]);
    visit(c + nx, f.north[c]);
    if (i > 0) visit(c - 1, f.east[c - 1]);
    if (c >= nx) visit(c - nx, f.north[c - nx]);
  }
  return seen;
}

void check_conductivity_options(double gamma, double floor) {
  if (!(gamma >= 1.0 && gamma <= kMaxGamma)) {
    std::ostringstream msg;
    msg << "gamma must lie in [1, " << kMaxGamma << "], got " << gamma;
    throw Error(ErrorCode::kUsage, msg.str());
  }
  if (!(floor >= 0.0 && floor <= 1.0)) {
    throw Error(ErrorCode::kUsage, "floor must lie in [0, 1]");
  }
}

void assign_cell_states(const FitnessMap& p, const std::vector<std::uint8_t>& connected,
                        Potential& out) {
  const GridGeometry& g = p.geometry();
  out.state = Field<CellState>(g, CellState::kForbidden);
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    if (connected[c]) {
      out.state.storage()[c] = CellState::kActive;
      ++out.unknowns;
    } else if (p.storage()[c] > 0.0) {
      out.state.storage()[c] = CellState::kExcluded;
      ++out.excluded_cells;
    } else {
      ++out.forbidden_cells;
    }
  }
}

}  // namespace detail

using detail::assign_cell_states;
using detail::cell_text;
using detail::check_conductivity_options;
using detail::check_endpoint;
using detail::harmonic_mean;
using detail::reachable;

std::string_view objective_name(Objective objective) {
  return objective == Objective::kRisk ? "risk" : "harmonic";
}

FitnessMap conductivity(const FitnessMap& p, double gamma, double floor) {
  check_conductivity_options(gamma, floor);
  FitnessMap out = p;
  if (gamma != 1.0) {
    for (double& v : out.storage()) {
      if (v > 0.0) v = std::max(std::pow(v, gamma), kMinSharpenedConductivity);
    }
  }
  if (floor > 0.0) {
    for (double& v : out.storage()) v = std::max(v, floor);
  }
  return out;
}

FaceConductances face_conductances(const FitnessMap& p) {
  const GridGeometry& g = p.geometry();
  FaceConductances f;
  f.east.assign(g.cell_count(), 0.0);
  f.north.assign(g.cell_count(), 0.0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      if (i + 1 < g.nx) f.east[c] = harmonic_mean(p(i, j), p(i + 1, j));
      if (j + 1 < g.ny) f.north[c] = harmonic_mean(p(i, j), p(i, j + 1));
    }
  }
  return f;
}

AssembledSystem assemble_system(const FaceConductances& faces, const Field<CellState>& state) {
  const GridGeometry& g = state.geometry();
  const std::size_t n = g.cell_count();
  AssembledSystem out;
  StencilSystem& a = out.system;
  a.nx = g.nx;
  a.ny = g.ny;
  a.east.assign(n, 0.0);
  a.north.assign(n, 0.0);
  a.diag_extra.assign(n, 0.0);
  a.unknown.assign(n, 0);
  out.rhs.assign(n, 0.0);
  const auto& s = state.storage();
  for (std::size_t c = 0; c < n; ++c) a.unknown[c] = s[c] == CellState::kActive;
  auto dirichlet_value = [](CellState st) { return st == CellState::kSource ? 1.0 : 0.0; };
  auto is_fixed = [](CellState st) { return st == CellState::kSource || st == CellState::kSink; };
  // Each face either couples two unknowns, or moves to the diagonal and right-hand side of the
  // unknown beside a fixed cell (V = 1 at the start, V = 0 at the goal: eq. 10's data).
  auto couple = [&](std::size_t c, std::size_t d, double gf, double& slot) {
    if (gf == 0.0) return;
    if (a.unknown[c] && a.unknown[d]) {
      slot = gf;
    } else if (a.unknown[c] && is_fixed(s[d])) {
      a.diag_extra[c] += gf;
      out.rhs[c] += gf * dirichlet_value(s[d]);
    } else if (a.unknown[d] && is_fixed(s[c])) {
      a.diag_extra[d] += gf;
      out.rhs[d] += gf * dirichlet_value(s[c]);
    }
  };
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  for (std::size_t c = 0; c < n; ++c) {
    if (c % nx + 1 < nx) couple(c, c + 1, faces.east[c], a.east[c]);
    if (c + nx < n) couple(c, c + nx, faces.north[c], a.north[c]);
  }
  return out;
}

Potential solve_potential(const FitnessMap& p_in, CellIndex start, CellIndex goal,
                          const PotentialOptions& options, const SolveControl& control,
                          const Field<double>* warm_start) {
  validate_fitness(p_in);
  if (options.objective == Objective::kRisk) {
    // The screened field needs no start: it is solved towards the goal, the start is checked
    // as the harmonic solve checks it.
    check_risk_options(options);
    const GridGeometry& g = p_in.geometry();
    if (start == goal && g.contains(start)) {
      throw Error(ErrorCode::kInvalidProblem,
                  "start and goal lie in the same cell " + cell_text(start) + "; nothing to plan");
    }
    check_endpoint(g, p_in, start, "start");
    check_endpoint(g, p_in, goal, "goal");
    Potential out = solve_screened_potential(p_in, goal, options, control);
    if (out.state[start] == CellState::kExcluded) {
      throw Error(ErrorCode::kNoPath, "no path: goal cell " + cell_text(goal) +
                                          " is not connected to start cell " + cell_text(start) +
                                          " through cells with P > 0");
    }
    return out;
  }
  check_conductivity_options(options.gamma, options.floor);
  if (options.setting != HpfSetting::kNeumann) {
    std::string msg = "solve_potential solves the neumann setting; ";
    msg.append(hpf_setting_name(options.setting))
        .append(" needs no start: use solve_goal_potential");
    throw Error(ErrorCode::kUsage, msg);
  }
  const GridGeometry& g = p_in.geometry();
  if (start == goal && g.contains(start)) {
    throw Error(ErrorCode::kInvalidProblem,
                "start and goal lie in the same cell " + cell_text(start) + "; nothing to plan");
  }
  // Only gamma or a floor changes P; otherwise the user's map is used as it is, not copied.
  const bool changed = options.gamma != 1.0 || options.floor > 0.0;
  FitnessMap sigma;
  if (changed) sigma = conductivity(p_in, options.gamma, options.floor);
  const FitnessMap& p = changed ? sigma : p_in;
  check_endpoint(g, p, start, "start");
  check_endpoint(g, p, goal, "goal");

  Potential out;
  out.start = start;
  out.goal = goal;
  out.faces = face_conductances(p);
  const std::vector<std::uint8_t> connected = reachable(g, out.faces, start);
  if (!connected[g.index(goal)]) {
    throw Error(ErrorCode::kNoPath, "no path: goal cell " + cell_text(goal) +
                                        " is not connected to start cell " + cell_text(start) +
                                        " through cells with P > 0");
  }
  assign_cell_states(p, connected, out);
  out.state[start] = CellState::kSource;
  out.state[goal] = CellState::kSink;
  out.unknowns -= 2;

  const AssembledSystem sys = assemble_system(out.faces, out.state);
  std::vector<double> x(g.cell_count(), 0.0);
  const bool warm = warm_start != nullptr && warm_start->size() == x.size();
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (sys.system.unknown[c]) x[c] = warm ? std::clamp(warm_start->storage()[c], 0.0, 1.0) : 0.0;
  }
  std::unique_ptr<LinearSolver> solver = make_solver(options.solver);
  out.report = solver->solve(sys.system, sys.rhs, x, options.solver_params, control);
  if (!out.report.converged) {
    std::ostringstream msg;
    msg << "solver " << out.report.solver << " did not converge: relative residual "
        << out.report.relative_residual << " after " << out.report.iterations
        << " iterations (tolerance " << options.solver_params.rel_tol << ")";
    throw Error(ErrorCode::kNotConverged, msg.str());
  }
  // Forbidden and excluded cells hold V = 1, the maximum, so no descent ever leads into them.
  out.v = Field<double>(g, 1.0);
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (sys.system.unknown[c]) out.v.storage()[c] = x[c];
  }
  out.v[goal] = 0.0;
  out.v[start] = 1.0;
  return out;
}

double dirichlet_energy(const FaceConductances& faces, const Field<CellState>& state,
                        const Field<double>& v) {
  const GridGeometry& g = state.geometry();
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  const std::size_t n = g.cell_count();
  const auto& s = state.storage();
  const auto& x = v.storage();
  double e = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    if (!is_admissible(s[c])) continue;
    if (c % nx + 1 < nx && is_admissible(s[c + 1]))
      e += faces.east[c] * (x[c] - x[c + 1]) * (x[c] - x[c + 1]);
    if (c + nx < n && is_admissible(s[c + nx]))
      e += faces.north[c] * (x[c] - x[c + nx]) * (x[c] - x[c + nx]);
  }
  return e;
}

}  // namespace ghpf
