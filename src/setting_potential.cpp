// SPDX-License-Identifier: Apache-2.0
// The start-free settings of Fig. 7 (docs/settings.md): non-homogeneous Neumann, Dirichlet and
// biharmonic, each towards the goal alone.
#include "ghpf/setting_potential.hpp"

#include <algorithm>
#include <sstream>

#include "biharmonic.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "ghpf/validate.hpp"
#include "potential_detail.hpp"

namespace ghpf {

namespace {

constexpr int kDi[4] = {1, -1, 0, 0};
constexpr int kDj[4] = {0, 0, 1, -1};

// The cell roles of a goal-only problem: unknowns are the cells connected to the goal.
void classify(const FitnessMap& p, Potential& out) {
  const GridGeometry& g = p.geometry();
  const std::vector<std::uint8_t> connected = detail::reachable(g, out.faces, out.goal);
  detail::assign_cell_states(p, connected, out);
  out.state[out.goal] = CellState::kSink;
  --out.unknowns;
  if (out.unknowns == 0) {
    throw Error(ErrorCode::kNoPath, "no path: goal cell " + detail::cell_text(out.goal) +
                                        " has no neighbour with P > 0; nothing leads to it");
  }
}

// Dirichlet data V = 1 on the map edge and on every face of a P = 0 cell: the face sits half a
// cell from the centre, so its conductance is 2 P (the half cell's), moved to the diagonal and,
// times V = 1, to the right-hand side.
void add_dirichlet_walls(const FitnessMap& p, const Field<CellState>& state, AssembledSystem& s) {
  const GridGeometry& g = p.geometry();
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (state(i, j) != CellState::kActive) continue;
      const std::size_t c = g.index(i, j);
      for (int k = 0; k < 4; ++k) {
        const CellIndex n{i + kDi[k], j + kDj[k]};
        if (g.contains(n) && state[n] != CellState::kForbidden) continue;
        const double half_cell = 2.0 * p(i, j);
        s.system.diag_extra[c] += half_cell;
        s.rhs[c] += half_cell;
      }
    }
  }
}

// Non-homogeneous Neumann data: the same inflow through every map-edge face of an active cell,
// 1 in all, so that the goal (V = 0) absorbs a unit current (the flux balance of eq. 9).
void add_edge_inflow(const Field<CellState>& state, AssembledSystem& s) {
  const GridGeometry& g = state.geometry();
  std::vector<std::size_t> faces;  // one entry per edge face, its cell
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (state(i, j) != CellState::kActive) continue;
      for (int k = 0; k < 4; ++k) {
        if (!g.contains({i + kDi[k], j + kDj[k]})) faces.push_back(g.index(i, j));
      }
    }
  }
  if (faces.empty()) {
    throw Error(ErrorCode::kInvalidProblem,
                "neumann-inflow: no cell connected to the goal lies on the map edge, so no "
                "current can flow in (a walled map: use dirichlet)");
  }
  const double q = 1.0 / static_cast<double>(faces.size());
  for (const std::size_t c : faces) s.rhs[c] += q;
}

void require_converged(const SolveReport& report, const PotentialOptions& options) {
  if (report.converged) return;
  std::ostringstream msg;
  msg << "solver " << report.solver << " did not converge: relative residual "
      << report.relative_residual << " after " << report.iterations << " iterations (tolerance "
      << options.solver_params.rel_tol << ")";
  throw Error(ErrorCode::kNotConverged, msg.str());
}

}  // namespace

Potential solve_goal_potential(const FitnessMap& p_in, CellIndex goal,
                               const PotentialOptions& options, const SolveControl& control) {
  validate_fitness(p_in);
  if (options.objective == Objective::kRisk) {
    return solve_screened_potential(p_in, goal, options, control);
  }
  if (options.setting == HpfSetting::kNeumann) {
    throw Error(ErrorCode::kUsage,
                "the neumann setting needs a start (its source): use solve_potential");
  }
  const GridGeometry& g = p_in.geometry();
  // sigma = max(P^gamma, floor), as in eq. (10)'s solve (gamma and floor checked there too).
  const FitnessMap p = conductivity(p_in, options.gamma, options.floor);
  detail::check_endpoint(g, p, goal, "goal");

  Potential out;
  out.start = {-1, -1};
  out.goal = goal;
  out.setting = options.setting;
  out.faces = face_conductances(p);
  classify(p, out);

  std::vector<double> x(g.cell_count(), 0.0);
  if (options.setting == HpfSetting::kBiharmonic) {
    out.report = detail::solve_biharmonic(out.state, options, control, x);
  } else {
    AssembledSystem sys = assemble_system(out.faces, out.state);
    if (options.setting == HpfSetting::kDirichlet) {
      add_dirichlet_walls(p, out.state, sys);
    } else {
      add_edge_inflow(out.state, sys);
    }
    out.report =
        make_solver(options.solver)->solve(sys.system, sys.rhs, x, options.solver_params, control);
  }
  require_converged(out.report, options);

  out.v = Field<double>(g, 1.0);
  double top = 0.0;
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (out.state.storage()[c] != CellState::kActive) continue;
    out.v.storage()[c] = x[c];
    top = std::max(top, x[c]);
  }
  out.v[goal] = 0.0;
  // The inflow's V is defined up to its scale (the current); 1 at its largest value puts it in
  // the [0, 1] of the other settings, with forbidden cells still at the maximum.
  if (options.setting == HpfSetting::kNeumannInflow && top > 0.0) {
    for (std::size_t c = 0; c < x.size(); ++c) {
      if (out.state.storage()[c] == CellState::kActive) out.v.storage()[c] /= top;
    }
  }
  return out;
}

}  // namespace ghpf
