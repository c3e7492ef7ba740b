// SPDX-License-Identifier: Apache-2.0
// Internal header: the halo exchange of a band field, and the solves of the band system.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <span>
#include <vector>

#include "ghpf/distributed.hpp"
#include "ghpf/solver/solver.hpp"
#include "ghpf/solver/stencil.hpp"

namespace ghpf::distributed::detail {

/// Cells per row of the band's last axis: nx in 2D, nx * ny in 3D.
template <int D>
std::size_t row_cells(const Geometry<D>& g) {
  return D == 2 ? static_cast<std::size_t>(g.nx) : g.layer_size();
}

/// Fills the halo rows of `data` (band + halo, row_cells values a row) with the neighbours'
/// owned edge rows; the owned rows are unchanged. Collective over comm.
void exchange_halo_bytes(MPI_Comm comm, const Band& band, std::size_t row_bytes,
                         unsigned char* data);

template <class T>
void exchange_halo(MPI_Comm comm, const Band& band, std::size_t row_cells, std::span<T> data) {
  exchange_halo_bytes(comm, band, row_cells * sizeof(T),
                      reinterpret_cast<unsigned char*>(data.data()));
}

/// Reachability from the start on the band + halo grid `g` through faces > 0: local BFS, halo
/// exchange of the flags, repeated until no rank changes (MPI_Allreduce of a flag). `start_local`
/// is the start's local index, or -1 when this rank does not own it. Returns the flags; `rounds`
/// the exchanges taken.
template <int D>
std::vector<std::uint8_t> reachable_across(MPI_Comm comm, const Band& band, const Geometry<D>& g,
                                           const FaceConductances& faces, long long start_local,
                                           int& rounds);

/// Solves the band's rows of the global system (the owned rows of `a`, assembled on band + halo)
/// with hypre over comm; x: band + halo, the owned unknowns are written. The report's residuals
/// are left to the caller (they need the halo of x).
SolveReport solve_boomeramg(MPI_Comm comm, const Band& band, const StencilSystem& a,
                            std::span<const double> b, std::span<double> x,
                            const SolverParams& params);
SolveReport solve_pfmg(MPI_Comm comm, const Band& band, const StencilSystem& a,
                       std::span<const double> b, std::span<double> x, const SolverParams& params);

}  // namespace ghpf::distributed::detail
