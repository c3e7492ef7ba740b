// SPDX-License-Identifier: Apache-2.0
// The start-free settings of Fig. 7 (docs/settings.md): non-homogeneous Neumann, Dirichlet and
// biharmonic, each towards the goal alone.
#include "ghpf/potential/setting_potential.hpp"

#include <algorithm>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "potential/biharmonic.hpp"
#include "potential/potential_detail.hpp"

namespace ghpf {

namespace detail {

// The cell roles of a goal-only problem: unknowns are the cells connected to the goal.
template <int D>
void classify_towards_goal(const Fitness<D>& sigma, const FaceConductances& faces,
                           BasicPotential<D>& out) {
  const std::vector<std::uint8_t> connected = detail::reachable(sigma.geometry(), faces, out.goal);
  detail::assign_cell_states(sigma, connected, out);
  out.state[out.goal] = CellState::kSink;
  --out.unknowns;
  if (out.unknowns == 0) {
    throw Error(ErrorCode::kNoPath, std::string("no path: goal ") + kCellWord<D> + " " +
                                        index_text(out.goal) +
                                        " has no neighbour with P > 0; nothing leads to it");
  }
}

}  // namespace detail

namespace {

// Calls f(c, open) for each of the 2 D faces of active cell c: open is false where the face
// lies on the grid's edge.
template <int D, class F>
void for_each_face(const Field<CellState, D>& state, std::size_t c, F&& f) {
  const Geometry<D>& g = state.geometry();
  const Index<D> cell = g.cell_of_index(c);
  for (int axis = 0; axis < D; ++axis) {
    for (const int step : {1, -1}) {
      Index<D> n = cell;
      n[axis] += step;
      f(n, g.contains(n));
    }
  }
}

}  // namespace

namespace detail {

// Dirichlet data V = 1 on the map edge and on every face of a P = 0 cell: the face sits half a
// cell from the centre, so its conductance is 2 P (the half cell's), moved to the diagonal and,
// times V = 1, to the right-hand side. reassemble_rows repeats this order row by row.
template <int D>
void add_dirichlet_walls(const Fitness<D>& sigma, const Field<CellState, D>& state,
                         AssembledSystem& s) {
  const std::vector<CellState>& roles = state.storage();
  for (std::size_t c = 0; c < roles.size(); ++c) {
    if (roles[c] != CellState::kActive) continue;
    for_each_face(state, c, [&](const Index<D>& n, bool inside) {
      if (inside && state[n] != CellState::kForbidden) return;
      const double half_cell = 2.0 * sigma.storage()[c];
      s.system.diag_extra[c] += half_cell;
      s.rhs[c] += half_cell;
    });
  }
}

}  // namespace detail

namespace {

// Non-homogeneous Neumann data: the same inflow through every map-edge face of an active cell,
// 1 in all, so that the goal (V = 0) absorbs a unit current (the flux balance of eq. 9).
template <int D>
void add_edge_inflow(const Field<CellState, D>& state, AssembledSystem& s) {
  const std::vector<CellState>& roles = state.storage();
  std::vector<std::size_t> faces;  // one entry per edge face, its cell
  for (std::size_t c = 0; c < roles.size(); ++c) {
    if (roles[c] != CellState::kActive) continue;
    for_each_face(state, c, [&](const Index<D>&, bool inside) {
      if (!inside) faces.push_back(c);
    });
  }
  if (faces.empty()) {
    throw Error(ErrorCode::kInvalidProblem, std::string("neumann-inflow: no ") + kCellWord<D> +
                                                " connected to the goal lies on the " +
                                                kGridWord<D> +
                                                " edge, so no current can flow in (a walled " +
                                                kGridWord<D> + ": use dirichlet)");
  }
  const double q = 1.0 / static_cast<double>(faces.size());
  for (const std::size_t c : faces) s.rhs[c] += q;
}

}  // namespace

template <int D>
BasicPotential<D> solve_goal_potential(const Fitness<D>& p_in, Index<D> goal,
                                       const PotentialOptions& options, const SolveControl& control,
                                       const std::type_identity_t<Field<double, D>>* warm_start) {
  validate_fitness(p_in);
  if (options.objective == Objective::kRisk) {
    return solve_screened_potential(p_in, goal, options, control);
  }
  if (options.setting == HpfSetting::kNeumann) {
    throw Error(ErrorCode::kUsage,
                "the neumann setting needs a start (its source): use solve_potential");
  }
  if (D == 3 && options.setting == HpfSetting::kBiharmonic) {
    throw Error(ErrorCode::kUsage,
                "the biharmonic setting plans on 2D maps only (its clamped-plate stencil is "
                "2D); in a volume choose neumann, neumann-inflow or dirichlet");
  }
  // sigma = max(P^gamma, floor), as in eq. (10)'s solve (gamma and floor checked there too).
  const Fitness<D> p = conductivity(p_in, options.gamma, options.floor);
  detail::check_endpoint(p, goal, "goal");

  BasicPotential<D> out;
  for (int axis = 0; axis < D; ++axis) out.start[axis] = -1;
  out.goal = goal;
  out.setting = options.setting;
  out.faces = face_conductances(p);
  detail::classify_towards_goal(p, out.faces, out);

  std::vector<double> x(p.size(), 0.0);
  if constexpr (D == 2) {
    if (options.setting == HpfSetting::kBiharmonic) {
      out.report = detail::solve_biharmonic(out.state, options, control, x);
    }
  }
  if (options.setting != HpfSetting::kBiharmonic) {
    AssembledSystem sys = assemble_system(out.faces, out.state);
    if constexpr (D == 3) out.faces = FaceConductances{};  // as in solve_potential: V and roles
    if (options.setting == HpfSetting::kDirichlet) {
      detail::add_dirichlet_walls(p, out.state, sys);
      if (warm_start != nullptr && warm_start->size() == x.size()) {
        for (std::size_t c = 0; c < x.size(); ++c) {
          if (sys.system.unknown[c]) x[c] = std::clamp(warm_start->storage()[c], 0.0, 1.0);
        }
      }
    } else {
      add_edge_inflow(out.state, sys);
    }
    out.report =
        make_solver(options.solver)->solve(sys.system, sys.rhs, x, options.solver_params, control);
  }
  detail::require_converged(out.report, options);

  out.v = Field<double, D>(p.geometry(), 1.0);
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

template void detail::classify_towards_goal<2>(const Fitness<2>&, const FaceConductances&,
                                               BasicPotential<2>&);
template void detail::classify_towards_goal<3>(const Fitness<3>&, const FaceConductances&,
                                               BasicPotential<3>&);
template void detail::add_dirichlet_walls<2>(const Fitness<2>&, const Field<CellState, 2>&,
                                             AssembledSystem&);
template void detail::add_dirichlet_walls<3>(const Fitness<3>&, const Field<CellState, 3>&,
                                             AssembledSystem&);
template BasicPotential<2> solve_goal_potential<2>(const Fitness<2>&, Index<2>,
                                                   const PotentialOptions&, const SolveControl&,
                                                   const Field<double, 2>*);
template BasicPotential<3> solve_goal_potential<3>(const Fitness<3>&, Index<3>,
                                                   const PotentialOptions&, const SolveControl&,
                                                   const Field<double, 3>*);

}  // namespace ghpf
