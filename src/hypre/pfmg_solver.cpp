// SPDX-License-Identifier: Apache-2.0
// hypre-pfmg: hypre's PCG with a PFMG V-cycle as preconditioner, on the Struct interface.
#include <HYPRE_struct_ls.h>
#include <_hypre_struct_mv.h>  // hypre_StructInnerProd, for the progress residual

#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include "hypre/hypre_monitor.hpp"
#include "hypre/hypre_runtime.hpp"
#include "hypre/hypre_solvers.hpp"

namespace ghpf::detail {

namespace {

// Stencil entries in the order the values are passed: centre, west, east, south, north.
constexpr int kEntries = 5;
constexpr std::array<std::array<HYPRE_Int, 2>, kEntries> kOffsets{
    {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}}};

// The hypre objects of one solve, destroyed in reverse order of creation.
struct StructObjects {
  HYPRE_StructGrid grid = nullptr;
  HYPRE_StructStencil stencil = nullptr;
  HYPRE_StructMatrix matrix = nullptr;
  HYPRE_StructVector b = nullptr;
  HYPRE_StructVector x = nullptr;
  HYPRE_StructSolver pcg = nullptr;
  HYPRE_StructSolver pfmg = nullptr;
  StructObjects() = default;
  StructObjects(const StructObjects&) = delete;
  StructObjects& operator=(const StructObjects&) = delete;
  ~StructObjects() {
    if (pcg) HYPRE_StructPCGDestroy(pcg);
    if (pfmg) HYPRE_StructPFMGDestroy(pfmg);
    if (x) HYPRE_StructVectorDestroy(x);
    if (b) HYPRE_StructVectorDestroy(b);
    if (matrix) HYPRE_StructMatrixDestroy(matrix);
    if (stencil) HYPRE_StructStencilDestroy(stencil);
    if (grid) HYPRE_StructGridDestroy(grid);
    HYPRE_ClearAllErrors();
  }
};

// The data the preconditioner wrapper needs; hypre passes it back as the "solver" handle.
struct MonitoredPfmg {
  HYPRE_StructSolver pfmg;
  PcgMonitor* monitor;
};

HYPRE_Int monitored_pfmg_solve(HYPRE_StructSolver self, HYPRE_StructMatrix a, HYPRE_StructVector r,
                               HYPRE_StructVector z) {
  auto* m = reinterpret_cast<MonitoredPfmg*>(self);
  const double r_norm = m->monitor->wants_residual() ? std::sqrt(hypre_StructInnerProd(r, r)) : 0.0;
  if (!m->monitor->on_precondition(r_norm)) return HYPRE_StructVectorSetConstantValues(z, 0.0);
  return HYPRE_StructPFMGSolve(m->pfmg, a, r, z);
}

HYPRE_Int monitored_pfmg_setup(HYPRE_StructSolver self, HYPRE_StructMatrix a, HYPRE_StructVector b,
                               HYPRE_StructVector x) {
  return HYPRE_StructPFMGSetup(reinterpret_cast<MonitoredPfmg*>(self)->pfmg, a, b, x);
}

void assemble(StructObjects& h, MPI_Comm comm, const StencilSystem& a, std::span<const double> b,
              std::span<const double> x) {
  const HYPRE_Int lower[2] = {0, 0};
  const HYPRE_Int upper[2] = {a.nx - 1, a.ny - 1};
  check_hypre(HYPRE_StructGridCreate(comm, 2, &h.grid), "StructGridCreate");
  check_hypre(HYPRE_StructGridSetExtents(h.grid, const_cast<HYPRE_Int*>(lower),
                                         const_cast<HYPRE_Int*>(upper)),
              "StructGridSetExtents");
  check_hypre(HYPRE_StructGridAssemble(h.grid), "StructGridAssemble");
  check_hypre(HYPRE_StructStencilCreate(2, kEntries, &h.stencil), "StructStencilCreate");
  for (int e = 0; e < kEntries; ++e) {
    HYPRE_Int offset[2] = {kOffsets[e][0], kOffsets[e][1]};
    check_hypre(HYPRE_StructStencilSetElement(h.stencil, e, offset), "StructStencilSetElement");
  }
  check_hypre(HYPRE_StructMatrixCreate(comm, h.grid, h.stencil, &h.matrix), "StructMatrixCreate");
  check_hypre(HYPRE_StructMatrixInitialize(h.matrix), "StructMatrixInitialize");
  check_hypre(HYPRE_StructVectorCreate(comm, h.grid, &h.b), "StructVectorCreate");
  check_hypre(HYPRE_StructVectorCreate(comm, h.grid, &h.x), "StructVectorCreate");
  check_hypre(HYPRE_StructVectorInitialize(h.b), "StructVectorInitialize");
  check_hypre(HYPRE_StructVectorInitialize(h.x), "StructVectorInitialize");

  // One grid row at a time, so the staging buffers stay small.
  HYPRE_Int entries[kEntries] = {0, 1, 2, 3, 4};
  std::vector<double> values(static_cast<std::size_t>(kEntries) * a.nx);
  std::vector<double> b_row(a.nx), x_row(a.nx);
  const std::size_t n = static_cast<std::size_t>(a.nx);
  for (int j = 0; j < a.ny; ++j) {
    for (int i = 0; i < a.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i);
      double* v = &values[static_cast<std::size_t>(kEntries) * i];
      if (!a.unknown[c]) {  // identity row, decoupled: every face of c is 0
        v[0] = 1.0;
        v[1] = v[2] = v[3] = v[4] = 0.0;
        b_row[i] = x_row[i] = 0.0;
        continue;
      }
      v[0] = a.diagonal(c);
      v[1] = i > 0 ? -a.east[c - 1] : 0.0;
      v[2] = -a.east[c];
      v[3] = j > 0 ? -a.north[c - n] : 0.0;
      v[4] = -a.north[c];
      b_row[i] = b[c];
      x_row[i] = x[c];
    }
    HYPRE_Int lo[2] = {0, j};
    HYPRE_Int hi[2] = {a.nx - 1, j};
    check_hypre(HYPRE_StructMatrixSetBoxValues(h.matrix, lo, hi, kEntries, entries, values.data()),
                "StructMatrixSetBoxValues");
    check_hypre(HYPRE_StructVectorSetBoxValues(h.b, lo, hi, b_row.data()),
                "StructVectorSetBoxValues");
    check_hypre(HYPRE_StructVectorSetBoxValues(h.x, lo, hi, x_row.data()),
                "StructVectorSetBoxValues");
  }
  check_hypre(HYPRE_StructMatrixAssemble(h.matrix), "StructMatrixAssemble");
  check_hypre(HYPRE_StructVectorAssemble(h.b), "StructVectorAssemble");
  check_hypre(HYPRE_StructVectorAssemble(h.x), "StructVectorAssemble");
}

void copy_solution(const StructObjects& h, const StencilSystem& a, std::span<double> x) {
  std::vector<double> row(a.nx);
  const std::size_t n = static_cast<std::size_t>(a.nx);
  for (int j = 0; j < a.ny; ++j) {
    HYPRE_Int lo[2] = {0, j};
    HYPRE_Int hi[2] = {a.nx - 1, j};
    check_hypre(HYPRE_StructVectorGetBoxValues(h.x, lo, hi, row.data()),
                "StructVectorGetBoxValues");
    for (int i = 0; i < a.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i);
      if (a.unknown[c]) x[c] = row[i];
    }
  }
}

}  // namespace

SolveReport HyprePfmgCgSolver::solve(const StencilSystem& a, std::span<const double> b,
                                     std::span<double> x, const SolverParams& params,
                                     const SolveControl& control) {
  SolveStart start = start_solve(name(), a, b, x, params, control);
  if (start.already_converged()) return start.report;

  MPI_Comm comm = hypre_communicator();  // MPI start-up is not setup of this solve
  const auto t0 = std::chrono::steady_clock::now();
  StructObjects h;
  assemble(h, comm, a, b, x);

  // One PFMG V-cycle from a zero guess per application, otherwise hypre's PFMG defaults, set
  // here so they are on record: Galerkin coarse operators, one pre- and one post-sweep of
  // weighted Jacobi (symmetric, as CG needs), relaxation skipped where the coarsening allows.
  // Symmetric red-black Gauss-Seidel (relax type 2) was faster on white noise but gave NaN on
  // maps with exact zeros (tests/core/test_solvers.cpp, obstacles_zero).
  check_hypre(HYPRE_StructPFMGCreate(comm, &h.pfmg), "StructPFMGCreate");
  HYPRE_StructPFMGSetMaxIter(h.pfmg, 1);
  HYPRE_StructPFMGSetTol(h.pfmg, 0.0);
  HYPRE_StructPFMGSetZeroGuess(h.pfmg);
  HYPRE_StructPFMGSetRAPType(h.pfmg, 0);
  HYPRE_StructPFMGSetRelaxType(h.pfmg, 1);
  HYPRE_StructPFMGSetNumPreRelax(h.pfmg, 1);
  HYPRE_StructPFMGSetNumPostRelax(h.pfmg, 1);
  HYPRE_StructPFMGSetSkipRelax(h.pfmg, 1);

  PcgMonitor run_monitor(control, start.b_norm);
  MonitoredPfmg wrapped{h.pfmg, &run_monitor};
  check_hypre(HYPRE_StructPCGCreate(comm, &h.pcg), "StructPCGCreate");
  HYPRE_StructPCGSetTol(h.pcg, params.rel_tol);
  HYPRE_StructPCGSetAbsoluteTol(h.pcg, params.abs_tol);
  HYPRE_StructPCGSetMaxIter(
      h.pcg, params.max_iterations > 0 ? params.max_iterations : kHypreDefaultMaxIterations);
  HYPRE_StructPCGSetTwoNorm(h.pcg, 1);  // ||r||_2 against ||b||_2: ghpf's stopping rule
  HYPRE_PCGSetRecomputeResidual(reinterpret_cast<HYPRE_Solver>(h.pcg), 1);
  HYPRE_StructPCGSetPrecond(h.pcg, monitored_pfmg_solve, monitored_pfmg_setup,
                            reinterpret_cast<HYPRE_StructSolver>(&wrapped));
  check_hypre(HYPRE_StructPCGSetup(h.pcg, h.matrix, h.b, h.x), "StructPCGSetup");
  const auto t1 = std::chrono::steady_clock::now();

  check_hypre(HYPRE_StructPCGSolve(h.pcg, h.matrix, h.b, h.x), "StructPCGSolve");
  run_monitor.rethrow_if_stopped();
  HYPRE_Int iterations = 0;
  HYPRE_StructPCGGetNumIterations(h.pcg, &iterations);
  copy_solution(h, a, x);
  const auto t2 = std::chrono::steady_clock::now();

  start.report.iterations = iterations;
  start.report.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  start.report.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  finish_solve(start, a, b, x);
  return start.report;
}

}  // namespace ghpf::detail
