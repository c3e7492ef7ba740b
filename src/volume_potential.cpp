// SPDX-License-Identifier: Apache-2.0
#include "ghpf/volume_potential.hpp"

#include <algorithm>
#include <deque>
#include <memory>
#include <sstream>
#include <string>

#include "ghpf/error.hpp"
#include "ghpf/potential/screened_potential.hpp"

namespace ghpf {

namespace {

std::string voxel_text(VoxelIndex c) {
  return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ", " + std::to_string(c.k) + ")";
}

void check_endpoint(const FitnessVolume& p, VoxelIndex c, double floor, const char* what) {
  const VolumeGeometry& g = p.geometry();
  if (!g.contains(c)) {
    throw Error(ErrorCode::kInvalidProblem, std::string(what) + " voxel " + voxel_text(c) +
                                                " is outside the " + std::to_string(g.nx) + " x " +
                                                std::to_string(g.ny) + " x " +
                                                std::to_string(g.nz) + " volume");
  }
  if (!(std::max(p[c], floor) > 0.0)) {
    throw Error(ErrorCode::kInvalidProblem,
                std::string(what) + " voxel " + voxel_text(c) + " is forbidden (P = 0)");
  }
}

}  // namespace

void classify_voxels(const FitnessVolume& p, VoxelIndex start, VoxelIndex goal, double floor,
                     VolumePotential& out) {
  const VolumeGeometry& g = p.geometry();
  if (start == goal && g.contains(start)) {
    throw Error(ErrorCode::kInvalidProblem,
                "start and goal lie in the same voxel " + voxel_text(start) + "; nothing to plan");
  }
  check_endpoint(p, start, floor, "start");
  check_endpoint(p, goal, floor, "goal");
  const std::size_t n = g.voxel_count();
  const std::vector<double>& pv = p.storage();
  out.start = start;
  out.goal = goal;
  out.state = VolumeField<CellState>(g, CellState::kForbidden);
  std::vector<CellState>& s = out.state.storage();
  for (std::size_t c = 0; c < n; ++c) {
    if (std::max(pv[c], floor) > 0.0) s[c] = CellState::kExcluded;
  }
  // Breadth-first from the start through faces of positive conductance: between two voxels
  // with P > 0 (the harmonic mean is positive exactly then). The state doubles as the mark.
  const std::size_t sx = static_cast<std::size_t>(g.nx);
  const std::size_t sxy = g.layer_size();
  std::deque<std::size_t> queue{g.index(start)};
  s[g.index(start)] = CellState::kActive;
  auto visit = [&](std::size_t d) {
    if (s[d] == CellState::kExcluded) {
      s[d] = CellState::kActive;
      queue.push_back(d);
    }
  };
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const std::size_t i = c % sx;
    const std::size_t j = (c / sx) % static_cast<std::size_t>(g.ny);
    const std::size_t k = c / sxy;
    if (i + 1 < sx) visit(c + 1);
    if (i > 0) visit(c - 1);
    if (j + 1 < static_cast<std::size_t>(g.ny)) visit(c + sx);
    if (j > 0) visit(c - sx);
    if (k + 1 < static_cast<std::size_t>(g.nz)) visit(c + sxy);
    if (k > 0) visit(c - sxy);
  }
  if (s[g.index(goal)] != CellState::kActive) {
    throw Error(ErrorCode::kNoPath, "no path: goal voxel " + voxel_text(goal) +
                                        " is not connected to start voxel " + voxel_text(start) +
                                        " through voxels with P > 0");
  }
  out.unknowns = out.excluded_voxels = out.forbidden_voxels = 0;
  for (const CellState st : s) {
    if (st == CellState::kActive) ++out.unknowns;
    if (st == CellState::kExcluded) ++out.excluded_voxels;
    if (st == CellState::kForbidden) ++out.forbidden_voxels;
  }
  out.state[start] = CellState::kSource;
  out.state[goal] = CellState::kSink;
  out.unknowns -= 2;
}

AssembledSystem assemble_volume_system(const FitnessVolume& p, const VolumeField<CellState>& state,
                                       double floor) {
  const VolumeGeometry& g = p.geometry();
  const std::size_t n = g.voxel_count();
  AssembledSystem out;
  StencilSystem& a = out.system;
  a.nx = g.nx;
  a.ny = g.ny;
  a.nz = g.nz;
  a.east.assign(n, 0.0);
  a.north.assign(n, 0.0);
  a.up.assign(n, 0.0);
  a.diag_extra.assign(n, 0.0);
  a.unknown.assign(n, 0);
  out.rhs.assign(n, 0.0);
  const std::vector<CellState>& s = state.storage();
  const std::vector<double>& pv = p.storage();
  for (std::size_t c = 0; c < n; ++c) a.unknown[c] = s[c] == CellState::kActive;
  auto is_fixed = [](CellState st) { return st == CellState::kSource || st == CellState::kSink; };
  // Each face couples two unknowns, or moves to the diagonal and right-hand side of the unknown
  // beside a fixed voxel (V = 1 at the start, V = 0 at the goal: eq. 10's data), as in 2D.
  auto couple = [&](std::size_t c, std::size_t d, auto& slot) {
    const double gf = volume_face_conductance(pv[c], pv[d], floor);
    if (gf == 0.0) return;
    if (a.unknown[c] && a.unknown[d]) {
      slot[c] = gf;
    } else if (a.unknown[c] && is_fixed(s[d])) {
      a.diag_extra[c] += gf;
      out.rhs[c] += s[d] == CellState::kSource ? gf : 0.0;
    } else if (a.unknown[d] && is_fixed(s[c])) {
      a.diag_extra[d] += gf;
      out.rhs[d] += s[c] == CellState::kSource ? gf : 0.0;
    }
  };
  const std::size_t sx = static_cast<std::size_t>(g.nx);
  const std::size_t sxy = g.layer_size();
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.index(i, j, k);
        if (i + 1 < g.nx) couple(c, c + 1, a.east);
        if (j + 1 < g.ny) couple(c, c + sx, a.north);
        if (k + 1 < g.nz) couple(c, c + sxy, a.up);
      }
    }
  }
  return out;
}

VolumePotential solve_potential(const FitnessVolume& p, VoxelIndex start, VoxelIndex goal,
                                const PotentialOptions& options, const SolveControl& control) {
  validate_fitness(p);
  if (options.objective == Objective::kRisk) {
    check_risk_options(options);
    VolumePotential probe;
    classify_voxels(p, start, goal, 0.0, probe);  // the harmonic solve's endpoint checks
    VolumePotential out = solve_screened_potential(p, goal, options, control);
    return out;
  }
  if (!(options.floor >= 0.0 && options.floor <= 1.0)) {
    throw Error(ErrorCode::kUsage, "floor must lie in [0, 1]");
  }
  VolumePotential out;
  classify_voxels(p, start, goal, options.floor, out);
  std::unique_ptr<LinearSolver> solver = make_solver(options.solver);  // kUsage before work
  std::vector<double> x(p.size(), 0.0);
  {
    AssembledSystem sys = assemble_volume_system(p, out.state, options.floor);
    out.report = solver->solve(sys.system, sys.rhs, x, options.solver_params, control);
  }  // the system and the solver's hierarchy go before V is built
  solver.reset();
  if (!out.report.converged) {
    std::ostringstream msg;
    msg << "solver " << out.report.solver << " did not converge: relative residual "
        << out.report.relative_residual << " after " << out.report.iterations
        << " iterations (tolerance " << options.solver_params.rel_tol << ")";
    throw Error(ErrorCode::kNotConverged, msg.str());
  }
  // Forbidden and excluded voxels hold V = 1, the maximum, so no descent leads into them. V
  // takes over the solution vector: no second copy of the volume.
  const std::vector<CellState>& s = out.state.storage();
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (s[c] != CellState::kActive) x[c] = s[c] == CellState::kSink ? 0.0 : 1.0;
  }
  out.v = VolumeField<double>(p.geometry(), std::move(x));
  return out;
}

double dirichlet_energy(const FitnessVolume& p, const VolumePotential& potential, double floor) {
  const VolumeGeometry& g = p.geometry();
  const std::vector<CellState>& s = potential.state.storage();
  const std::vector<double>& v = potential.v.storage();
  const std::vector<double>& pv = p.storage();
  const std::size_t offsets[3] = {1, static_cast<std::size_t>(g.nx), g.layer_size()};
  double e = 0.0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.index(i, j, k);
        if (!is_admissible(s[c])) continue;
        const bool inside[3] = {i + 1 < g.nx, j + 1 < g.ny, k + 1 < g.nz};
        for (int axis = 0; axis < 3; ++axis) {
          const std::size_t d = c + offsets[axis];
          if (!inside[axis] || !is_admissible(s[d])) continue;
          e += volume_face_conductance(pv[c], pv[d], floor) * (v[c] - v[d]) * (v[c] - v[d]);
        }
      }
    }
  }
  return e;
}

}  // namespace ghpf
