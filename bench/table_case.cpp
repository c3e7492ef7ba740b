// SPDX-License-Identifier: Apache-2.0
#include "table_case.hpp"

#include <cmath>
#include <cstdint>
#include <deque>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "ghpf/potential/potential.hpp"

namespace ghpf::bench {

namespace {

// A /proc/self/status field in bytes (VmRSS, VmHWM); -1 if absent.
double status_bytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field + ":") {
      double kib = 0.0;
      in >> kib;
      return kib * 1024.0;
    }
    in.ignore(4096, '\n');
  }
  return -1.0;
}

bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";  // resets VmHWM to the current RSS (Linux >= 4.0)
  out.flush();
  return static_cast<bool>(out);
}

// Cell roles as solve_potential assigns them: the cells connected to the start through faces
// with g > 0 take part; the start is the source, the goal the sink.
Field<CellState> cell_states(const FitnessMap& p, const FaceConductances& f, CellIndex start,
                             CellIndex goal) {
  const GridGeometry& g = p.geometry();
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  Field<CellState> state(g, CellState::kForbidden);
  for (std::size_t k = 0; k < g.cell_count(); ++k) {
    if (p.storage()[k] > 0.0) state.storage()[k] = CellState::kExcluded;
  }
  std::deque<std::size_t> queue{g.index(start)};
  state[start] = CellState::kActive;
  auto visit = [&](std::size_t d, double conductance) {
    if (conductance > 0.0 && state.storage()[d] != CellState::kActive) {
      state.storage()[d] = CellState::kActive;
      queue.push_back(d);
    }
  };
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    if (c % nx + 1 < nx) visit(c + 1, f.east[c]);
    if (c % nx > 0) visit(c - 1, f.east[c - 1]);
    if (c + nx < g.cell_count()) visit(c + nx, f.north[c]);
    if (c >= nx) visit(c - nx, f.north[c - nx]);
  }
  state[start] = CellState::kSource;
  state[goal] = CellState::kSink;
  return state;
}

// ||flux imbalance over the active cells|| / ||current into the source's neighbours||, from P
// (harmonic-mean faces, eq. 10) and V alone: it shares no code with the solvers.
double independent_relative_residual(const FitnessMap& p, const Field<CellState>& state,
                                     const std::vector<double>& x) {
  const GridGeometry& g = p.geometry();
  auto v = [&](int i, int j) {
    const CellState s = state(i, j);
    return s == CellState::kSource ? 1.0 : s == CellState::kSink ? 0.0 : x[g.index(i, j)];
  };
  auto conductance = [](double a, double b) { return a > 0 && b > 0 ? 2 * a * b / (a + b) : 0.0; };
  double r2 = 0.0;
  double b2 = 0.0;
  const int di[4] = {1, -1, 0, 0};
  const int dj[4] = {0, 0, 1, -1};
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (state(i, j) != CellState::kActive) continue;
      double imbalance = 0.0;
      double injected = 0.0;
      for (int k = 0; k < 4; ++k) {
        const int a = i + di[k];
        const int b = j + dj[k];
        if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
        const double c = conductance(p(i, j), p(a, b));
        imbalance += c * (v(a, b) - v(i, j));
        if (state(a, b) == CellState::kSource) injected += c;
      }
      r2 += imbalance * imbalance;
      b2 += injected * injected;
    }
  }
  return b2 > 0.0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
}

// The 3D counterpart: the 7-point flux imbalance from P and V alone.
double independent_relative_residual(const FitnessVolume& p, const VolumeField<CellState>& state,
                                     const std::vector<double>& x) {
  const VolumeGeometry& g = p.geometry();
  auto v = [&](int i, int j, int k) {
    const CellState s = state(i, j, k);
    return s == CellState::kSource ? 1.0 : s == CellState::kSink ? 0.0 : x[g.index(i, j, k)];
  };
  auto conductance = [](double a, double b) { return a > 0 && b > 0 ? 2 * a * b / (a + b) : 0.0; };
  const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  double r2 = 0.0;
  double b2 = 0.0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        if (state(i, j, k) != CellState::kActive) continue;
        double imbalance = 0.0;
        double injected = 0.0;
        for (const auto& e : d) {
          const VoxelIndex o{i + e[0], j + e[1], k + e[2]};
          if (!g.contains(o)) continue;
          const double c = conductance(p(i, j, k), p[o]);
          imbalance += c * (v(o.i, o.j, o.k) - v(i, j, k));
          if (state[o] == CellState::kSource) injected += c;
        }
        r2 += imbalance * imbalance;
        b2 += injected * injected;
      }
    }
  }
  return b2 > 0.0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
}

// Solves `sys` from x0 = 0, measuring the memory the solve adds (CaseResult::solver_bytes).
CaseResult measured_solve(LinearSolver& solver, const AssembledSystem& sys,
                          const SolverParams& params, std::vector<double>& x) {
  CaseResult out;
  x.assign(sys.system.size(), 0.0);
  out.cells = sys.system.size();
  const double rss_before = status_bytes("VmRSS");
  const bool peak_reset = reset_peak_rss();
  const SolveReport report = solver.solve(sys.system, sys.rhs, x, params, {});
  const double peak = status_bytes("VmHWM");
  if (peak_reset && rss_before >= 0.0 && peak >= 0.0) out.solver_bytes = peak - rss_before;
  out.iterations = report.iterations;
  out.converged = report.converged;
  out.setup_seconds = report.setup_seconds;
  out.solve_seconds = report.solve_seconds;
  out.solver_residual = report.relative_residual;
  return out;
}

void warm_up(const std::string& solver) {
  const FitnessMap p(GridGeometry{8, 8, 1.0, {0.0, 0.0}}, 1.0);
  PotentialOptions o;
  o.solver = solver;
  solve_potential(p, {0, 0}, {7, 7}, o);
}

}  // namespace

CaseResult run_case(TableKind kind, int n, const std::string& solver, const SolverParams& params,
                    const MapSources& sources) {
  warm_up(solver);
  std::unique_ptr<LinearSolver> linear = make_solver(solver);
  const TableProblem t = make_table_problem(kind, n, sources);
  const FaceConductances faces = face_conductances(t.p);
  const Field<CellState> state = cell_states(t.p, faces, t.start, t.goal);
  const AssembledSystem sys = assemble_system(faces, state);
  std::vector<double> x;
  CaseResult out = measured_solve(*linear, sys, params, x);
  out.independent_residual = independent_relative_residual(t.p, state, x);
  return out;
}

CaseResult run_volume_case(TableKind kind, int n, const std::string& solver,
                           const SolverParams& params) {
  warm_up(solver);
  std::unique_ptr<LinearSolver> linear = make_solver(solver);
  const VolumeProblem t = make_volume_problem(kind, n);
  VolumePotential roles;
  classify_cells(t.p, t.start, t.goal, roles);
  const AssembledSystem sys = assemble_system(face_conductances(t.p), roles.state);
  std::vector<double> x;
  CaseResult out = measured_solve(*linear, sys, params, x);
  out.independent_residual = independent_relative_residual(t.p, roles.state, x);
  return out;
}

}  // namespace ghpf::bench
