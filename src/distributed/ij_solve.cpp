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
  h.assemble(comm, a, b, x, gid, own_begin, own_end, lower, upper);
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
  h.copy_solution(gid, own_begin, own_end, x);
  const auto t2 = std::chrono::steady_clock::now();

  SolveReport report;
  report.solver = "hypre-boomeramg";
  report.iterations = iterations;
  report.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  report.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  return report;
}

}  // namespace ghpf::distributed::detail
