// SPDX-License-Identifier: Apache-2.0
// hypre-pfmg: hypre's PCG with a PFMG V-cycle as preconditioner, on the Struct interface.
#include <HYPRE_struct_ls.h>
#include <_hypre_struct_mv.h>  // hypre_StructInnerProd, for the progress residual

#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include "solver/hypre/hypre_monitor.hpp"
#include "solver/hypre/hypre_objects.hpp"
#include "solver/hypre/hypre_runtime.hpp"
#include "solver/hypre/hypre_solvers.hpp"

namespace ghpf::detail {

namespace {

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

int dimension(const StencilSystem& a) {
  return a.nz > 1 ? 3 : 2;
}

// Calls f(j, k, lower, upper) for every grid row of cells: the box hypre's Set/GetBoxValues take.
template <class F>
void for_each_row(const StencilSystem& a, F&& f) {
  for (int k = 0; k < a.nz; ++k) {
    for (int j = 0; j < a.ny; ++j) {
      HYPRE_Int lower[3] = {0, j, k};
      HYPRE_Int upper[3] = {a.nx - 1, j, k};
      f(j, k, lower, upper);
    }
  }
}

void assemble(StructObjects& h, MPI_Comm comm, const StencilSystem& a, std::span<const double> b,
              std::span<const double> x) {
  const int dim = dimension(a);
  const int entries = 2 * dim + 1;
  HYPRE_Int lower[3] = {0, 0, 0};
  HYPRE_Int upper[3] = {a.nx - 1, a.ny - 1, a.nz - 1};
  h.create(comm, dim, entries, lower, upper);

  // One grid row at a time, so the staging buffers stay small.
  std::vector<double> values, b_row, x_row;
  for_each_row(a, [&](int j, int k, HYPRE_Int* lo, HYPRE_Int* hi) {
    h.set_row(a, j, k, lo, hi, entries, dim == 3 && a.has_up(), b, x, values, b_row, x_row);
  });
  h.assemble();
}

void copy_solution(const StructObjects& h, const StencilSystem& a, std::span<double> x) {
  std::vector<double> row(a.nx);
  const std::size_t n = static_cast<std::size_t>(a.nx);
  for_each_row(a, [&](int j, int k, HYPRE_Int* lo, HYPRE_Int* hi) {
    check_hypre(HYPRE_StructVectorGetBoxValues(h.x, lo, hi, row.data()),
                "StructVectorGetBoxValues");
    const std::size_t base = (static_cast<std::size_t>(k) * a.ny + j) * n;
    for (int i = 0; i < a.nx; ++i) {
      if (a.unknown[base + i]) x[base + i] = row[i];
    }
  });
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

  h.create_pfmg(comm);  // the preconditioner of hypre_objects.hpp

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

  check_hypre_solve(HYPRE_StructPCGSolve(h.pcg, h.matrix, h.b, h.x), "StructPCGSolve");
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
