// SPDX-License-Identifier: Apache-2.0
// hypre-boomeramg across ranks: hypre's PCG with a BoomerAMG V-cycle, on IJ/ParCSR. The unknowns
// are numbered in cell order over the whole grid, as the single-process solver numbers them, so
// each rank's rows are one contiguous range [ilower, iupper] and one rank builds exactly the
// single-process matrix.
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

#include <chrono>
#include <limits>
#include <vector>

#include "distributed/band_detail.hpp"
#include "solver/hypre/hypre_objects.hpp"
#include "solver/hypre/hypre_runtime.hpp"
#include "solver/hypre/hypre_solvers.hpp"

namespace ghpf::distributed::detail {

namespace {

using ghpf::detail::check_hypre;
using ghpf::detail::check_hypre_solve;
using ghpf::detail::IjObjects;

}  // namespace

SolveReport solve_boomeramg(MPI_Comm comm, const Band& band, const StencilSystem& a,
                            std::span<const double> b, std::span<double> x,
                            const SolverParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t row = a.nz > 1 ? a.layer() : static_cast<std::size_t>(a.nx);
  const std::size_t own_begin = static_cast<std::size_t>(band.halo_below) * row;
  const std::size_t own_end = own_begin + static_cast<std::size_t>(band.count) * row;

  // Global row numbers: this rank's unknowns follow those of the ranks below (an exclusive
  // prefix sum); the halo's numbers come from their owners.
  long long own = 0;
  for (std::size_t c = own_begin; c < own_end; ++c) own += a.unknown[c] ? 1 : 0;
  long long offset = 0;
  long long total = 0;
  MPI_Exscan(&own, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(&own, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  if (total > static_cast<long long>(std::numeric_limits<HYPRE_BigInt>::max())) {
    throw Error(ErrorCode::kTooLarge,
                "hypre-boomeramg: more unknowns than this hypre build's indices hold");
  }
  std::vector<HYPRE_BigInt> gid(a.size(), -1);
  {
    HYPRE_BigInt next = static_cast<HYPRE_BigInt>(offset);
    for (std::size_t c = own_begin; c < own_end; ++c) {
      if (a.unknown[c]) gid[c] = next++;
    }
    exchange_halo(comm, band, row, std::span<HYPRE_BigInt>(gid));
  }
  const HYPRE_BigInt lower = static_cast<HYPRE_BigInt>(offset);
  const HYPRE_BigInt upper = static_cast<HYPRE_BigInt>(offset + own - 1);

  IjObjects h;
  check_hypre(HYPRE_IJMatrixCreate(comm, lower, upper, lower, upper, &h.matrix), "IJMatrixCreate");
  check_hypre(HYPRE_IJMatrixSetObjectType(h.matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
  {
    std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(own), a.has_up() ? 7 : 5);
    check_hypre(HYPRE_IJMatrixSetRowSizes(h.matrix, sizes.data()), "IJMatrixSetRowSizes");
  }
  check_hypre(HYPRE_IJMatrixInitialize(h.matrix), "IJMatrixInitialize");
  const std::size_t n = static_cast<std::size_t>(a.nx);
  const std::size_t s = a.layer();
  const bool up = a.has_up();
  std::vector<HYPRE_Int> ncols;
  std::vector<HYPRE_BigInt> rows_here, cols;
  std::vector<double> values;
  // One grid row of cells at a time, entries in the single-process order (diagonal, west, east,
  // south, north, down, up).
  for (std::size_t r0 = own_begin; r0 < own_end; r0 += n) {
    ncols.clear();
    rows_here.clear();
    cols.clear();
    values.clear();
    for (std::size_t c = r0; c < r0 + n; ++c) {
      if (gid[c] < 0) continue;
      const std::size_t i = c % n;
      const std::size_t j = (c / n) % static_cast<std::size_t>(a.ny);
      const std::size_t k = c / s;
      HYPRE_Int count = 1;
      cols.push_back(gid[c]);
      values.push_back(a.diagonal(c));
      auto couple = [&](std::size_t other, double g) {
        if (g != 0.0 && gid[other] >= 0) {
          cols.push_back(gid[other]);
          values.push_back(-g);
          ++count;
        }
      };
      if (i > 0) couple(c - 1, a.east[c - 1]);
      if (i + 1 < n) couple(c + 1, a.east[c]);
      if (j > 0) couple(c - n, a.north[c - n]);
      if (j + 1 < static_cast<std::size_t>(a.ny)) couple(c + n, a.north[c]);
      if (up && k > 0) couple(c - s, a.up[c - s]);
      if (up && k + 1 < static_cast<std::size_t>(a.nz)) couple(c + s, a.up[c]);
      rows_here.push_back(gid[c]);
      ncols.push_back(count);
    }
    if (rows_here.empty()) continue;
    check_hypre(HYPRE_IJMatrixSetValues(h.matrix, static_cast<HYPRE_Int>(rows_here.size()),
                                        ncols.data(), rows_here.data(), cols.data(), values.data()),
                "IJMatrixSetValues");
  }
  check_hypre(HYPRE_IJMatrixAssemble(h.matrix), "IJMatrixAssemble");

  std::vector<HYPRE_BigInt> indices;
  std::vector<double> b_values, x_values;
  indices.reserve(static_cast<std::size_t>(own));
  for (std::size_t c = own_begin; c < own_end; ++c) {
    if (gid[c] < 0) continue;
    indices.push_back(gid[c]);
    b_values.push_back(b[c]);
    x_values.push_back(x[c]);
  }
  for (auto [vector, values_in] : {std::pair{&h.b, &b_values}, std::pair{&h.x, &x_values}}) {
    check_hypre(HYPRE_IJVectorCreate(comm, lower, upper, vector), "IJVectorCreate");
    check_hypre(HYPRE_IJVectorSetObjectType(*vector, HYPRE_PARCSR), "IJVectorSetObjectType");
    check_hypre(HYPRE_IJVectorInitialize(*vector), "IJVectorInitialize");
    if (own > 0) {
      check_hypre(HYPRE_IJVectorSetValues(*vector, static_cast<HYPRE_Int>(own), indices.data(),
                                          values_in->data()),
                  "IJVectorSetValues");
    }
    check_hypre(HYPRE_IJVectorAssemble(*vector), "IJVectorAssemble");
  }
  const auto [par_a, par_b, par_x] = h.parcsr();

  h.create_amg();  // the preconditioner of hypre_objects.hpp
  check_hypre(HYPRE_ParCSRPCGCreate(comm, &h.pcg), "ParCSRPCGCreate");
  HYPRE_ParCSRPCGSetTol(h.pcg, params.rel_tol);
  HYPRE_ParCSRPCGSetAbsoluteTol(h.pcg, params.abs_tol);
  HYPRE_ParCSRPCGSetMaxIter(h.pcg, params.max_iterations > 0
                                       ? params.max_iterations
                                       : ghpf::detail::kHypreDefaultMaxIterations);
  HYPRE_ParCSRPCGSetTwoNorm(h.pcg, 1);
  HYPRE_PCGSetRecomputeResidual(h.pcg, 1);
  HYPRE_ParCSRPCGSetPrecond(h.pcg, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, h.amg);
  check_hypre(HYPRE_ParCSRPCGSetup(h.pcg, par_a, par_b, par_x), "ParCSRPCGSetup");
  const auto t1 = std::chrono::steady_clock::now();
  check_hypre_solve(HYPRE_ParCSRPCGSolve(h.pcg, par_a, par_b, par_x), "ParCSRPCGSolve");
  HYPRE_Int iterations = 0;
  HYPRE_ParCSRPCGGetNumIterations(h.pcg, &iterations);
  if (own > 0) {
    check_hypre(
        HYPRE_IJVectorGetValues(h.x, static_cast<HYPRE_Int>(own), indices.data(), x_values.data()),
        "IJVectorGetValues");
  }
  std::size_t k = 0;
  for (std::size_t c = own_begin; c < own_end; ++c) {
    if (gid[c] >= 0) x[c] = x_values[k++];
  }
  const auto t2 = std::chrono::steady_clock::now();

  SolveReport report;
  report.solver = "hypre-boomeramg";
  report.iterations = iterations;
  report.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  report.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  return report;
}

}  // namespace ghpf::distributed::detail
