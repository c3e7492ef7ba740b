// SPDX-License-Identifier: Apache-2.0
// hypre-pfmg across ranks: hypre's PCG with a PFMG V-cycle on the Struct interface, each rank
// one box, its owned rows. Cells that are not unknowns are identity rows with zero right-hand
// side, as in the single-process backend (src/solver/hypre/pfmg_solver.cpp).
#include <HYPRE_struct_ls.h>

#include <array>
#include <chrono>
#include <vector>

#include "distributed/band_detail.hpp"
#include "solver/hypre/hypre_objects.hpp"
#include "solver/hypre/hypre_runtime.hpp"
#include "solver/hypre/hypre_solvers.hpp"

namespace ghpf::distributed::detail {

namespace {

using ghpf::detail::check_hypre;
using ghpf::detail::check_hypre_solve;
using ghpf::detail::StructObjects;

}  // namespace

SolveReport solve_pfmg(MPI_Comm comm, const Band& band, const StencilSystem& a,
                       std::span<const double> b, std::span<double> x, const SolverParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const int dim = a.nz > 1 || a.has_up() ? 3 : 2;
  const int entries = 2 * dim + 1;
  const int band_axis = dim - 1;
  // The owned box in whole-grid coordinates; the local grid's band axis starts local_first()
  // rows lower.
  HYPRE_Int lower[3] = {0, 0, 0};
  HYPRE_Int upper[3] = {a.nx - 1, a.ny - 1, a.nz - 1};
  lower[band_axis] = band.first;
  upper[band_axis] = band.first + band.count - 1;
  StructObjects h;
  h.create(comm, dim, entries, lower, upper);

  std::vector<double> values, b_row, x_row;  // one row's staging buffers
  // Each owned grid row of cells (fixed j, k), in local coordinates.
  auto for_each_owned_row = [&](auto&& f) {
    const int k_lo = dim == 3 ? band.halo_below : 0;
    const int k_hi = dim == 3 ? band.halo_below + band.count : 1;
    const int j_lo = dim == 2 ? band.halo_below : 0;
    const int j_hi = dim == 2 ? band.halo_below + band.count : a.ny;
    for (int k = k_lo; k < k_hi; ++k) {
      for (int j = j_lo; j < j_hi; ++j) {
        HYPRE_Int lo[3] = {0, j, k};
        HYPRE_Int hi[3] = {a.nx - 1, j, k};
        lo[band_axis] += band.local_first();
        hi[band_axis] += band.local_first();
        f(j, k, lo, hi);
      }
    }
  };
  for_each_owned_row([&](int j, int k, HYPRE_Int* lo, HYPRE_Int* hi) {
    h.set_row(a, j, k, lo, hi, entries, dim == 3, b, x, values, b_row, x_row);
  });
  h.assemble();

  h.create_pfmg(comm);  // the preconditioner of hypre_objects.hpp
  check_hypre(HYPRE_StructPCGCreate(comm, &h.pcg), "StructPCGCreate");
  HYPRE_StructPCGSetTol(h.pcg, params.rel_tol);
  HYPRE_StructPCGSetAbsoluteTol(h.pcg, params.abs_tol);
  HYPRE_StructPCGSetMaxIter(h.pcg, params.max_iterations > 0
                                       ? params.max_iterations
                                       : ghpf::detail::kHypreDefaultMaxIterations);
  HYPRE_StructPCGSetTwoNorm(h.pcg, 1);
  HYPRE_PCGSetRecomputeResidual(reinterpret_cast<HYPRE_Solver>(h.pcg), 1);
  HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, h.pfmg);
  check_hypre(HYPRE_StructPCGSetup(h.pcg, h.matrix, h.b, h.x), "StructPCGSetup");
  const auto t1 = std::chrono::steady_clock::now();
  check_hypre_solve(HYPRE_StructPCGSolve(h.pcg, h.matrix, h.b, h.x), "StructPCGSolve");
  HYPRE_Int iterations = 0;
  HYPRE_StructPCGGetNumIterations(h.pcg, &iterations);
  const std::size_t n = static_cast<std::size_t>(a.nx);
  for_each_owned_row([&](int j, int k, HYPRE_Int* lo, HYPRE_Int* hi) {
    check_hypre(HYPRE_StructVectorGetBoxValues(h.x, lo, hi, x_row.data()),
                "StructVectorGetBoxValues");
    const std::size_t base = (static_cast<std::size_t>(k) * a.ny + j) * n;
    for (int i = 0; i < a.nx; ++i) {
      if (a.unknown[base + i]) x[base + i] = x_row[i];
    }
  });
  const auto t2 = std::chrono::steady_clock::now();

  SolveReport report;
  report.solver = "hypre-pfmg";
  report.iterations = iterations;
  report.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  report.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  return report;
}

}  // namespace ghpf::distributed::detail
