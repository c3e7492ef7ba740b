// SPDX-License-Identifier: Apache-2.0
#include "ghpf/potential/potential.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "potential/potential_detail.hpp"

namespace ghpf {

namespace detail {

template <int D>
std::string size_text(const Geometry<D>& g) {
  std::string text;
  for (int axis = 0; axis < D; ++axis) {
    if (axis > 0) text.append(" x ");
    text.append(std::to_string(g.extent(axis)));
  }
  return text;
}

namespace {}  // namespace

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

template <int D>
void check_endpoint(const Fitness<D>& sigma, Index<D> c, const char* what) {
  const Geometry<D>& g = sigma.geometry();
  const std::string name = std::string(what) + " " + kCellWord<D> + " " + index_text(c);
  if (!g.contains(c)) {
    throw Error(ErrorCode::kInvalidProblem,
                name + " is outside the " + size_text(g) + " " + kGridWord<D>);
  }
  if (!(sigma[c] > 0.0)) throw Error(ErrorCode::kInvalidProblem, name + " is forbidden (P = 0)");
}

template <int D>
void grow_reachable(const Geometry<D>& g, const FaceConductances& f, std::deque<std::size_t>& queue,
                    std::vector<std::uint8_t>& seen) {
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const Index<D> cell = g.cell_of_index(c);
    for (int axis = 0; axis < D; ++axis) {
      const std::vector<double>& faces = f.along(axis);
      const std::size_t s = g.stride(axis);
      // The face above c along this axis, and the one below (c - s); 0 on the last slice.
      if (faces[c] > 0.0 && !seen[c + s]) {
        seen[c + s] = 1;
        queue.push_back(c + s);
      }
      if (cell[axis] > 0 && faces[c - s] > 0.0 && !seen[c - s]) {
        seen[c - s] = 1;
        queue.push_back(c - s);
      }
    }
  }
}

template <int D>
std::vector<std::uint8_t> reachable(const Geometry<D>& g, const FaceConductances& f,
                                    Index<D> from) {
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::deque<std::size_t> queue{g.index(from)};
  seen[g.index(from)] = 1;
  grow_reachable(g, f, queue, seen);
  return seen;
}

template <int D>
void assign_cell_states(const Fitness<D>& sigma, const std::vector<std::uint8_t>& connected,
                        BasicPotential<D>& out) {
  const Geometry<D>& g = sigma.geometry();
  out.state = Field<CellState, D>(g, CellState::kForbidden);
  out.unknowns = out.excluded_cells = out.forbidden_cells = 0;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    if (connected[c]) {
      out.state.storage()[c] = CellState::kActive;
      ++out.unknowns;
    } else if (sigma.storage()[c] > 0.0) {
      out.state.storage()[c] = CellState::kExcluded;
      ++out.excluded_cells;
    } else {
      ++out.forbidden_cells;
    }
  }
}

void require_converged(const SolveReport& report, const PotentialOptions& options) {
  if (report.converged) return;
  std::ostringstream msg;
  msg << "solver " << report.solver << " did not converge: relative residual "
      << report.relative_residual << " after " << report.iterations << " iterations (tolerance "
      << options.solver_params.rel_tol << ")";
  throw Error(ErrorCode::kNotConverged, msg.str());
}

}  // namespace detail

std::string_view objective_name(Objective objective) {
  return objective == Objective::kRisk ? "risk" : "harmonic";
}

std::string_view risk_faces_name(RiskFaces faces) {
  return faces == RiskFaces::kFitted9 ? "fitted9" : faces == RiskFaces::kFitted ? "fitted" : "mean";
}

template <int D>
Fitness<D> conductivity(const Fitness<D>& p, double gamma, double floor) {
  detail::check_conductivity_options(gamma, floor);
  Fitness<D> out = p;
  if (gamma != 1.0 || floor > 0.0) {
    for (double& v : out.storage()) v = detail::conductivity_of(v, gamma, floor);
  }
  return out;
}

template <int D>
FaceConductances face_conductances(const Fitness<D>& p) {
  return detail::faces_from(p, [](double a, double b) { return detail::harmonic_mean(a, b); });
}

// The checks every start-goal problem takes before any work: not the same cell, both inside the
// grid and admissible (sigma > 0).
template <int D>
void check_endpoints(const Fitness<D>& sigma, Index<D> start, Index<D> goal) {
  if (start == goal && sigma.geometry().contains(start)) {
    throw Error(ErrorCode::kInvalidProblem, std::string("start and goal lie in the same ") +
                                                kCellWord<D> + " " + index_text(start) +
                                                "; nothing to plan");
  }
  detail::check_endpoint(sigma, start, "start");
  detail::check_endpoint(sigma, goal, "goal");
}

template <int D>
Error not_connected(Index<D> start, Index<D> goal) {
  return Error(ErrorCode::kNoPath, std::string("no path: goal ") + kCellWord<D> + " " +
                                       index_text(goal) + " is not connected to start " +
                                       kCellWord<D> + " " + index_text(start) + " through " +
                                       kCellWord<D> + "s with P > 0");
}

template <int D>
void classify_cells(const Fitness<D>& sigma, Index<D> start, Index<D> goal,
                    BasicPotential<D>& out) {
  const Geometry<D>& g = sigma.geometry();
  check_endpoints(sigma, start, goal);
  std::vector<std::uint8_t> connected;
  {
    const FaceConductances faces = face_conductances(sigma);
    connected = detail::reachable(g, faces, start);
  }
  if (!connected[g.index(goal)]) throw not_connected(start, goal);
  out.start = start;
  out.goal = goal;
  detail::assign_cell_states(sigma, connected, out);
  out.state[start] = CellState::kSource;
  out.state[goal] = CellState::kSink;
  out.unknowns -= 2;
}

template <int D>
AssembledSystem assemble_system(const FaceConductances& faces, const Field<CellState, D>& state) {
  const Geometry<D>& g = state.geometry();
  const std::size_t n = g.cell_count();
  AssembledSystem out;
  StencilSystem& a = out.system;
  a.nx = g.nx;
  a.ny = g.ny;
  if constexpr (D == 3) a.nz = g.nz;
  a.east.assign(n, 0.0);
  a.north.assign(n, 0.0);
  if constexpr (D == 3) a.up.assign(n, 0.0);
  a.diag_extra.assign(n, 0.0);
  a.unknown.assign(n, 0);
  out.rhs.assign(n, 0.0);
  const auto& s = state.storage();
  for (std::size_t c = 0; c < n; ++c) a.unknown[c] = s[c] == CellState::kActive;
  auto is_fixed = [](CellState st) { return st == CellState::kSource || st == CellState::kSink; };
  // Each face either couples two unknowns, or moves to the diagonal and right-hand side of the
  // unknown beside a fixed cell (V = 1 at the start, V = 0 at the goal: eq. 10's data).
  auto couple = [&](std::size_t c, std::size_t d, double gf, double& slot) {
    if (gf == 0.0) return;
    if (a.unknown[c] && a.unknown[d]) {
      slot = gf;
    } else if (a.unknown[c] && is_fixed(s[d])) {
      a.diag_extra[c] += gf;
      out.rhs[c] += s[d] == CellState::kSource ? gf : 0.0;
    } else if (a.unknown[d] && is_fixed(s[c])) {
      a.diag_extra[d] += gf;
      out.rhs[d] += s[c] == CellState::kSource ? gf : 0.0;
    }
  };
  // Cell by cell, its faces in axis order: the order in which a cell beside the source or the
  // sink sums its diagonal, kept so that the same map gives the same bits.
  for (std::size_t c = 0; c < n; ++c) {
    for (int axis = 0; axis < D; ++axis) {
      const double gf = faces.along(axis)[c];
      if (gf == 0.0) continue;
      std::vector<double>& slots = axis == 0 ? a.east : (axis == 1 ? a.north : a.up);
      couple(c, c + g.stride(axis), gf, slots[c]);
    }
  }
  return out;
}

namespace detail {

template <int D>
void update_faces(const Fitness<D>& sigma, std::span<const std::size_t> changed,
                  FaceConductances& faces) {
  const Geometry<D>& g = sigma.geometry();
  const std::vector<double>& s = sigma.storage();
  for (const std::size_t c : changed) {
    const Index<D> cell = g.cell_of_index(c);
    for (int axis = 0; axis < D; ++axis) {
      std::vector<double>& f = faces.along(axis);
      const std::size_t stride = g.stride(axis);
      if (cell[axis] + 1 < g.extent(axis)) f[c] = harmonic_mean(s[c], s[c + stride]);
      if (cell[axis] > 0) f[c - stride] = harmonic_mean(s[c - stride], s[c]);
    }
  }
}

template <int D>
void reassemble_rows(const Fitness<D>& sigma, const FaceConductances& faces,
                     const Field<CellState, D>& state, bool walls,
                     std::span<const std::size_t> rows, AssembledSystem& s) {
  const Geometry<D>& g = state.geometry();
  StencilSystem& a = s.system;
  const auto& st = state.storage();
  auto is_fixed = [](CellState x) { return x == CellState::kSource || x == CellState::kSink; };
  auto slots = [&](int axis) -> std::vector<double>& {
    return axis == 0 ? a.east : (axis == 1 ? a.north : a.up);
  };
  for (const std::size_t r : rows) {
    const Index<D> cell = g.cell_of_index(r);
    // The couplings of the faces above r (those below are the rows below's own): a face couples
    // two unknowns, or it is 0 in the operator (assemble_system's couple()).
    for (int axis = 0; axis < D; ++axis) {
      const double gf = faces.along(axis)[r];
      const bool both = gf != 0.0 && a.unknown[r] && a.unknown[r + g.stride(axis)];
      slots(axis)[r] = both ? gf : 0.0;
    }
    double diag = 0.0;
    double rhs = 0.0;
    if (a.unknown[r]) {
      // assemble_system visits the faces cell by cell, each cell's axes in order: row r hears
      // first from the faces below it (the largest stride, the lowest cell, first), then from
      // its own faces above, axis by axis.
      for (int axis = D - 1; axis >= 0; --axis) {
        if (cell[axis] == 0) continue;
        const std::size_t c = r - g.stride(axis);
        const double gf = faces.along(axis)[c];
        if (gf == 0.0 || !is_fixed(st[c])) continue;
        diag += gf;
        rhs += st[c] == CellState::kSource ? gf : 0.0;
      }
      for (int axis = 0; axis < D; ++axis) {
        const double gf = faces.along(axis)[r];
        if (gf == 0.0) continue;
        const std::size_t d = r + g.stride(axis);
        if (a.unknown[d] || !is_fixed(st[d])) continue;
        diag += gf;
        rhs += st[d] == CellState::kSource ? gf : 0.0;
      }
      if (walls) {
        // add_dirichlet_walls' order: per axis, the face above, then the face below.
        for (int axis = 0; axis < D; ++axis) {
          for (const int step : {1, -1}) {
            Index<D> n = cell;
            n[axis] += step;
            if (g.contains(n) && state[n] != CellState::kForbidden) continue;
            const double half_cell = 2.0 * sigma.storage()[r];
            diag += half_cell;
            rhs += half_cell;
          }
        }
      }
    }
    a.diag_extra[r] = diag;
    s.rhs[r] = rhs;
  }
}

}  // namespace detail

template <int D>
BasicPotential<D> solve_potential(const Fitness<D>& p_in, Index<D> start, Index<D> goal,
                                  const PotentialOptions& options, const SolveControl& control,
                                  const std::type_identity_t<Field<double, D>>* warm_start) {
  validate_fitness(p_in);
  if (options.objective == Objective::kRisk) {
    // The screened field needs no start: it is solved towards the goal, and the start is
    // checked as the harmonic solve checks it (outside, forbidden, equal, cut off).
    // The screened solve marks the cells cut off from the goal itself, so the start needs no
    // connectivity pass of its own: it is cut off exactly when the solve excludes it.
    check_risk_options(options);
    check_endpoints(p_in, start, goal);
    BasicPotential<D> out = solve_screened_potential(p_in, goal, options, control);
    if (out.state[start] == CellState::kExcluded) throw not_connected(start, goal);
    return out;
  }
  detail::check_conductivity_options(options.gamma, options.floor);
  if (options.setting != HpfSetting::kNeumann) {
    std::string msg = "solve_potential solves the neumann setting; ";
    msg.append(hpf_setting_name(options.setting))
        .append(" needs no start: use solve_goal_potential");
    throw Error(ErrorCode::kUsage, msg);
  }
  // Only gamma or a floor changes P; otherwise the user's map is used as it is, not copied.
  const bool changed = options.gamma != 1.0 || options.floor > 0.0;
  Fitness<D> sigma;
  if (changed) sigma = conductivity(p_in, options.gamma, options.floor);
  const Fitness<D>& p = changed ? sigma : p_in;

  BasicPotential<D> out;
  classify_cells(p, start, goal, out);
  std::unique_ptr<LinearSolver> solver = make_solver(options.solver);  // kUsage before work
  std::vector<double> x(p.size(), 0.0);
  {
    out.faces = face_conductances(p);
    AssembledSystem sys = assemble_system(out.faces, out.state);
    // A volume keeps V and the roles only: its faces go before the solve builds its hierarchy.
    if constexpr (D == 3) out.faces = FaceConductances{};
    const bool warm = warm_start != nullptr && warm_start->size() == x.size();
    for (std::size_t c = 0; c < x.size(); ++c) {
      if (sys.system.unknown[c]) x[c] = warm ? std::clamp(warm_start->storage()[c], 0.0, 1.0) : 0.0;
    }
    out.report = solver->solve(sys.system, sys.rhs, x, options.solver_params, control);
  }  // the system and the solver's hierarchy go before V is built
  solver.reset();
  detail::require_converged(out.report, options);
  // Forbidden and excluded cells hold V = 1, the maximum, so no descent ever leads into them. V
  // takes over the solution vector: no second copy of the grid.
  const std::vector<CellState>& s = out.state.storage();
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (s[c] != CellState::kActive) x[c] = s[c] == CellState::kSink ? 0.0 : 1.0;
  }
  out.v = Field<double, D>(p.geometry(), std::move(x));
  return out;
}

template <int D>
double dirichlet_energy(const FaceConductances& faces, const Field<CellState, D>& state,
                        const Field<double, D>& v) {
  const Geometry<D>& g = state.geometry();
  const std::size_t n = g.cell_count();
  const auto& s = state.storage();
  const auto& x = v.storage();
  double e = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    if (!is_admissible(s[c])) continue;
    const Index<D> cell = g.cell_of_index(c);
    for (int axis = 0; axis < D; ++axis) {
      const std::size_t d = c + g.stride(axis);
      if (cell[axis] + 1 < g.extent(axis) && is_admissible(s[d])) {
        e += faces.along(axis)[c] * (x[c] - x[d]) * (x[c] - x[d]);
      }
    }
  }
  return e;
}

template <int D>
double dirichlet_energy(const Fitness<D>& p, const BasicPotential<D>& potential, double floor) {
  return dirichlet_energy(face_conductances(conductivity(p, 1.0, floor)), potential.state,
                          potential.v);
}

// The two dimensions ghpf plans in; one list, so that 2D and 3D cannot drift apart.
#define GHPF_INSTANTIATE_POTENTIAL(D)                                                              \
  template Fitness<D> conductivity<D>(const Fitness<D>&, double, double);                          \
  template FaceConductances face_conductances<D>(const Fitness<D>&);                               \
  template void classify_cells<D>(const Fitness<D>&, Index<D>, Index<D>, BasicPotential<D>&);      \
  template AssembledSystem assemble_system<D>(const FaceConductances&,                             \
                                              const Field<CellState, D>&);                         \
  template BasicPotential<D> solve_potential<D>(const Fitness<D>&, Index<D>, Index<D>,             \
                                                const PotentialOptions&, const SolveControl&,      \
                                                const Field<double, D>*);                          \
  template double dirichlet_energy<D>(const FaceConductances&, const Field<CellState, D>&,         \
                                      const Field<double, D>&);                                    \
  template double dirichlet_energy<D>(const Fitness<D>&, const BasicPotential<D>&, double);        \
  template void detail::update_faces<D>(const Fitness<D>&, std::span<const std::size_t>,           \
                                        FaceConductances&);                                        \
  template void detail::reassemble_rows<D>(const Fitness<D>&, const FaceConductances&,             \
                                           const Field<CellState, D>&, bool,                       \
                                           std::span<const std::size_t>, AssembledSystem&);        \
  template void detail::check_endpoint<D>(const Fitness<D>&, Index<D>, const char*);               \
  template std::vector<std::uint8_t> detail::reachable<D>(const Geometry<D>&,                      \
                                                          const FaceConductances&, Index<D>);      \
  template void detail::grow_reachable<D>(const Geometry<D>&, const FaceConductances&,             \
                                          std::deque<std::size_t>&, std::vector<std::uint8_t>&);   \
  template std::string detail::size_text<D>(const Geometry<D>&);                                   \
  template void detail::assign_cell_states<D>(const Fitness<D>&, const std::vector<std::uint8_t>&, \
                                              BasicPotential<D>&);
GHPF_INSTANTIATE_POTENTIAL(2)
GHPF_INSTANTIATE_POTENTIAL(3)
#undef GHPF_INSTANTIATE_POTENTIAL

}  // namespace ghpf
