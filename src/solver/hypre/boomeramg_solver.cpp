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
std::vector<HYPRE_Int> number_unknowns(const StencilSystem& a, HYPRE_Int& count) {
  std::vector<HYPRE_Int> row(a.size(), -1);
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

void assemble(IjObjects& h, MPI_Comm comm, const StencilSystem& a, std::span<const double> b,
              std::span<const double> x, const std::vector<HYPRE_Int>& row, HYPRE_Int rows) {
  check_hypre(HYPRE_IJMatrixCreate(comm, 0, rows - 1, 0, rows - 1, &h.matrix), "IJMatrixCreate");
  check_hypre(HYPRE_IJMatrixSetObjectType(h.matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
  {
    std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(rows), a.has_up() ? 7 : 5);
    check_hypre(HYPRE_IJMatrixSetRowSizes(h.matrix, sizes.data()), "IJMatrixSetRowSizes");
  }
  check_hypre(HYPRE_IJMatrixInitialize(h.matrix), "IJMatrixInitialize");

  // One grid row of cells at a time: up to 5 (7 in 3D) entries per matrix row.
  const std::size_t n = static_cast<std::size_t>(a.nx);
  const std::size_t s = a.layer();
  const bool up = a.has_up();
  std::vector<HYPRE_Int> ncols, rows_here, cols;
  std::vector<double> values;
  for (int row_jk = 0; row_jk < a.ny * a.nz; ++row_jk) {
    const int j = row_jk % a.ny;
    const int k = row_jk / a.ny;
    ncols.clear();
    rows_here.clear();
    cols.clear();
    values.clear();
    for (int i = 0; i < a.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(row_jk) * n + static_cast<std::size_t>(i);
      if (row[c] < 0) continue;
      HYPRE_Int count = 1;
      cols.push_back(row[c]);
      values.push_back(a.diagonal(c));
      auto couple = [&](std::size_t other, double g) {
        if (g != 0.0 && row[other] >= 0) {
          cols.push_back(row[other]);
          values.push_back(-g);
          ++count;
        }
      };
      if (i > 0) couple(c - 1, a.east[c - 1]);
      if (i + 1 < a.nx) couple(c + 1, a.east[c]);
      if (j > 0) couple(c - n, a.north[c - n]);
      if (j + 1 < a.ny) couple(c + n, a.north[c]);
      if (up && k > 0) couple(c - s, a.up[c - s]);
      if (up && k + 1 < a.nz) couple(c + s, a.up[c]);
      rows_here.push_back(row[c]);
      ncols.push_back(count);
    }
    if (rows_here.empty()) continue;
    check_hypre(HYPRE_IJMatrixSetValues(h.matrix, static_cast<HYPRE_Int>(rows_here.size()),
                                        ncols.data(), rows_here.data(), cols.data(), values.data()),
                "IJMatrixSetValues");
  }
  check_hypre(HYPRE_IJMatrixAssemble(h.matrix), "IJMatrixAssemble");

  std::vector<HYPRE_Int> indices(static_cast<std::size_t>(rows));
  std::vector<double> b_values(static_cast<std::size_t>(rows)), x_values(indices.size());
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (row[c] < 0) continue;
    const auto k = static_cast<std::size_t>(row[c]);
    indices[k] = row[c];
    b_values[k] = b[c];
    x_values[k] = x[c];
  }
  for (auto [vector, values_in] : {std::pair{&h.b, &b_values}, std::pair{&h.x, &x_values}}) {
    check_hypre(HYPRE_IJVectorCreate(comm, 0, rows - 1, vector), "IJVectorCreate");
    check_hypre(HYPRE_IJVectorSetObjectType(*vector, HYPRE_PARCSR), "IJVectorSetObjectType");
    check_hypre(HYPRE_IJVectorInitialize(*vector), "IJVectorInitialize");
    check_hypre(HYPRE_IJVectorSetValues(*vector, rows, indices.data(), values_in->data()),
                "IJVectorSetValues");
    check_hypre(HYPRE_IJVectorAssemble(*vector), "IJVectorAssemble");
  }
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
  const std::vector<HYPRE_Int> row = number_unknowns(a, rows);
  IjObjects h;
  assemble(h, comm, a, b, x, row, rows);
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
  {
    std::vector<HYPRE_Int> indices(static_cast<std::size_t>(rows));
    std::vector<double> values(indices.size());
    for (HYPRE_Int k = 0; k < rows; ++k) indices[static_cast<std::size_t>(k)] = k;
    check_hypre(HYPRE_IJVectorGetValues(h.x, rows, indices.data(), values.data()),
                "IJVectorGetValues");
    for (std::size_t c = 0; c < a.size(); ++c) {
      if (row[c] >= 0) x[c] = values[static_cast<std::size_t>(row[c])];
    }
  }
  const auto t2 = std::chrono::steady_clock::now();

  start.report.iterations = iterations;
  start.report.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  start.report.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  finish_solve(start, a, b, x);
  return start.report;
}

}  // namespace ghpf::detail
