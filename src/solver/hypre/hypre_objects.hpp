// SPDX-License-Identifier: Apache-2.0
// Internal header: the hypre objects of one solve, owned and destroyed in reverse order of
// creation, and the 7-point Struct stencil's layout. Shared by the single-process backends
// (src/solver/hypre) and the solves across MPI ranks (src/distributed).
#pragma once

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_struct_ls.h>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "ghpf/solver/stencil.hpp"
#include "solver/hypre/hypre_runtime.hpp"

namespace ghpf::detail {

/// Struct stencil entries in the order the values are passed: centre, west, east, south, north,
/// and in 3D down, up. The grid is 2D when nz == 1, so PFMG never sees a trivial third direction.
inline constexpr int kStructStencilEntries = 7;
inline constexpr std::array<std::array<HYPRE_Int, 3>, kStructStencilEntries> kStructOffsets{
    {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};

/// hypre-pfmg's objects: a Struct grid, stencil, matrix, vectors, PCG and PFMG.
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
  /// Creates the grid of the box [lower, upper] (this process's part), the first `entries` of
  /// kStructOffsets as its stencil, and the matrix and both vectors on them, initialised.
  void create(MPI_Comm comm, int dim, int entries, HYPRE_Int lower[3], HYPRE_Int upper[3]);
  /// Sets grid row (j, k) of `a` (its cells' stencil values, b and x) on the box [lo, hi] of
  /// this grid; a cell that is not an unknown gets a decoupled identity row (its faces are 0).
  /// `with_up`: the 7-point stencil's vertical entries. `values`, `b_row`, `x_row` are staging
  /// buffers of a row, reused from row to row.
  void set_row(const StencilSystem& a, int j, int k, HYPRE_Int lo[3], HYPRE_Int hi[3], int entries,
               bool with_up, std::span<const double> b, std::span<const double> x,
               std::vector<double>& values, std::vector<double>& b_row, std::vector<double>& x_row);
  /// Assembles the matrix and both vectors once every row is set.
  void assemble();
  /// `pfmg` as the preconditioner ghpf uses: one PFMG V-cycle from a zero guess per application,
  /// otherwise hypre's PFMG defaults, set here so they are on record: Galerkin coarse operators,
  /// one pre- and one post-sweep of weighted Jacobi (symmetric, as CG needs), relaxation skipped
  /// where the coarsening allows. Symmetric red-black Gauss-Seidel (relax type 2) was faster on
  /// white noise but gave NaN on maps with exact zeros (tests/core/test_solvers.cpp,
  /// obstacles_zero).
  void create_pfmg(MPI_Comm comm);
};

/// The ParCSR objects of an assembled IJ system, as hypre's solvers take them.
struct ParCsrSystem {
  HYPRE_ParCSRMatrix a = nullptr;
  HYPRE_ParVector b = nullptr;
  HYPRE_ParVector x = nullptr;
};

/// hypre-boomeramg's objects: an IJ matrix and vectors, PCG and BoomerAMG.
struct IjObjects {
  HYPRE_IJMatrix matrix = nullptr;
  HYPRE_IJVector b = nullptr;
  HYPRE_IJVector x = nullptr;
  HYPRE_Solver pcg = nullptr;
  HYPRE_Solver amg = nullptr;
  IjObjects() = default;
  IjObjects(const IjObjects&) = delete;
  IjObjects& operator=(const IjObjects&) = delete;
  ~IjObjects() {
    if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    if (x) HYPRE_IJVectorDestroy(x);
    if (b) HYPRE_IJVectorDestroy(b);
    if (matrix) HYPRE_IJMatrixDestroy(matrix);
    HYPRE_ClearAllErrors();
  }
  /// Creates and assembles this process's rows [lower, upper] of the matrix and of b and x: the
  /// unknowns among the cells [cell_begin, cell_end) (whole grid rows of `a`), where id[c] is
  /// cell c's global row (-1: not an unknown; neighbours outside the range may be another
  /// process's rows). Entries of a row in the order diagonal, west, east, south, north, down, up.
  void assemble(MPI_Comm comm, const StencilSystem& a, std::span<const double> b,
                std::span<const double> x, std::span<const HYPRE_BigInt> id, std::size_t cell_begin,
                std::size_t cell_end, HYPRE_BigInt lower, HYPRE_BigInt upper);
  /// Copies the solution into x[c] for the unknowns among the cells [cell_begin, cell_end), as
  /// `assemble` numbered them; other cells keep their x.
  void copy_solution(std::span<const HYPRE_BigInt> id, std::size_t cell_begin, std::size_t cell_end,
                     std::span<double> x) const;
  /// The assembled matrix and vectors as ParCSR objects (owned by this).
  ParCsrSystem parcsr() const;
  /// `amg` as the preconditioner ghpf uses: hypre 2.26's default BoomerAMG (HMIS coarsening,
  /// extended+i interpolation with at most 4 entries per row, l1-Gauss-Seidel forward down /
  /// backward up, so the V-cycle is symmetric), strength threshold 0.25, one V-cycle from a
  /// zero guess per application.
  void create_amg();
};

}  // namespace ghpf::detail
