// SPDX-License-Identifier: Apache-2.0
// hypre-boomeramg: hypre's PCG with a BoomerAMG V-cycle as preconditioner, on IJ/ParCSR.
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "ghpf/error.hpp"
#include "solver/hypre/hypre_monitor.hpp"
#include "solver/hypre/hypre_objects.hpp"
#include "solver/hypre/hypre_runtime.hpp"
#include "solver/hypre/hypre_solvers.hpp"

namespace ghpf::detail {

namespace {

struct MonitoredAmg {
  HYPRE_Solver amg;
  PcgMonitor* monitor;
};

HYPRE_Int monitored_amg_solve(HYPRE_Solver self, HYPRE_ParCSRMatrix a, HYPRE_ParVector r,
                              HYPRE_ParVector z) {
  auto* m = reinterpret_cast<MonitoredAmg*>(self);
  double rr = 0.0;
  if (m->monitor->wants_residual()) HYPRE_ParVectorInnerProd(r, r, &rr);
  if (!m->monitor->on_precondition(std::sqrt(rr))) return HYPRE_ParVectorSetConstantValues(z, 0.0);
  return HYPRE_BoomerAMGSolve(m->amg, a, r, z);
}

HYPRE_Int monitored_amg_setup(HYPRE_Solver self, HYPRE_ParCSRMatrix a, HYPRE_ParVector b,
                              HYPRE_ParVector x) {
  return HYPRE_BoomerAMGSetup(reinterpret_cast<MonitoredAmg*>(self)->amg, a, b, x);
}

// Row numbers of the unknowns in cell order; -1 elsewhere.
std::vector<HYPRE_BigInt> number_unknowns(const StencilSystem& a, HYPRE_Int& count) {
  std::vector<HYPRE_BigInt> row(a.size(), -1);
  count = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (a.unknown[c]) {
      if (count == std::numeric_limits<HYPRE_Int>::max()) {
        throw Error(ErrorCode::kInvalidProblem,
                    "hypre-boomeramg: more unknowns than this hypre build's 32-bit indices hold");
      }
      row[c] = count++;
    }
  }
  return row;
}

}  // namespace

SolveReport HypreBoomerAmgCgSolver::solve(const StencilSystem& a, std::span<const double> b,
                                          std::span<double> x, const SolverParams& params,
                                          const SolveControl& control) {
  SolveStart start = start_solve(name(), a, b, x, params, control);
  if (start.already_converged()) return start.report;

  MPI_Comm comm = hypre_communicator();  // MPI start-up is not setup of this solve
  const auto t0 = std::chrono::steady_clock::now();
  HYPRE_Int rows = 0;
  const std::vector<HYPRE_BigInt> row = number_unknowns(a, rows);
  IjObjects h;
  h.assemble(comm, a, b, x, row, 0, a.size(), 0, rows - 1);
  const auto [par_a, par_b, par_x] = h.parcsr();

  h.create_amg();  // the preconditioner of hypre_objects.hpp

  PcgMonitor run_monitor(control, start.b_norm);
  MonitoredAmg wrapped{h.amg, &run_monitor};
  check_hypre(HYPRE_ParCSRPCGCreate(comm, &h.pcg), "ParCSRPCGCreate");
  HYPRE_ParCSRPCGSetTol(h.pcg, params.rel_tol);
  HYPRE_ParCSRPCGSetAbsoluteTol(h.pcg, params.abs_tol);
  HYPRE_ParCSRPCGSetMaxIter(
      h.pcg, params.max_iterations > 0 ? params.max_iterations : kHypreDefaultMaxIterations);
  HYPRE_ParCSRPCGSetTwoNorm(h.pcg, 1);
  HYPRE_PCGSetRecomputeResidual(h.pcg, 1);
  HYPRE_ParCSRPCGSetPrecond(h.pcg, monitored_amg_solve, monitored_amg_setup,
                            reinterpret_cast<HYPRE_Solver>(&wrapped));
  check_hypre(HYPRE_ParCSRPCGSetup(h.pcg, par_a, par_b, par_x), "ParCSRPCGSetup");
  const auto t1 = std::chrono::steady_clock::now();

  check_hypre_solve(HYPRE_ParCSRPCGSolve(h.pcg, par_a, par_b, par_x), "ParCSRPCGSolve");
  run_monitor.rethrow_if_stopped();
  HYPRE_Int iterations = 0;
  HYPRE_ParCSRPCGGetNumIterations(h.pcg, &iterations);
  h.copy_solution(row, 0, a.size(), x);
  const auto t2 = std::chrono::steady_clock::now();

  start.report.iterations = iterations;
  start.report.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  start.report.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  finish_solve(start, a, b, x);
  return start.report;
}

}  // namespace ghpf::detail
