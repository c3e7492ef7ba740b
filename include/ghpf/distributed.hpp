// SPDX-License-Identifier: Apache-2.0
// Eq. (10) solved across the ranks of an MPI communicator, the grid split into bands of rows (2D:
// y rows; 3D: z slabs) so that no rank holds the whole map (docs/distributed.md). Built only
// with hypre and MPI (GHPF_HAVE_DISTRIBUTED).
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/grid/grid.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::distributed {

/// The rows a rank owns, [first, first + count) of `total` along the last axis (y of a map, z of
/// a volume), and the halo rows it holds besides them on each side (0 at the grid's edge). In
/// row-major order the owned rows are one contiguous range of cell indices.
struct Band {
  int total = 0;
  int first = 0;
  int count = 0;
  int halo_below = 0;
  int halo_above = 0;

  /// First row of the band + halo, and its number of rows: the local grid a rank works on.
  int local_first() const { return first - halo_below; }
  int local_count() const { return halo_below + count + halo_above; }
};

/// Rows held as halo on each side by the solve and the tracer: one for the 5/7-point operator,
/// a second for the central differences of the policy at the band's edge.
inline constexpr int kDefaultHalo = 2;

/// The band of `rank` of `size`: `total` rows split as evenly as they go (the first total % size
/// ranks one row more), `halo` rows each side. Error(kUsage) when a band would have fewer rows
/// than the halo (too many ranks for the grid).
Band band_of(int total, int rank, int size, int halo = kDefaultHalo);

struct DistributedOptions {
  MPI_Comm comm = MPI_COMM_WORLD;
  /// gamma, floor, solver ("hypre-boomeramg" or "hypre-pfmg") and its stopping rule, as in the
  /// single-process solve_potential; the neumann setting and the harmonic objective only.
  PotentialOptions potential;
};

/// One rank's part of a solved potential: V and the cell roles on its band + halo (a grid of its
/// own, its origin shifted to the band's first row), the counts and the report of the whole.
template <int D>
struct BandPotential {
  Geometry<D> whole;
  Band band;
  Field<double, D> v;  ///< band + halo; 1 in forbidden and excluded cells, as solve_potential
  Field<CellState, D> state;  ///< band + halo
  Index<D> start{};           ///< cells of the whole grid
  Index<D> goal{};
  std::uint64_t unknowns = 0;  ///< of the whole grid (start and goal not counted)
  std::uint64_t excluded_cells = 0;
  std::uint64_t forbidden_cells = 0;
  int connectivity_rounds = 0;  ///< halo exchanges the connected-component pass took
  SolveReport report;           ///< residuals over the whole grid
};

/// Solves eq. (10) with this rank's band + halo of P (`local_p`, band.local_count() rows, as
/// read_npy_fitness_block gives it) on `whole`. Collective over options.comm. The same checks,
/// error codes and messages as solve_potential (kInvalidMap, kInvalidProblem, kNoPath,
/// kNotConverged, kUsage for what is not supported here), raised on every rank alike: the error
/// of the lowest rank that failed. Cells cut off from the start are found by a distributed
/// connected-component pass (reachability flags exchanged through the halo until no rank
/// changes), so the roles equal the single-process solve's.
template <int D>
BandPotential<D> solve_band_potential(const Fitness<D>& local_p, const Geometry<D>& whole,
                                      const Band& band, Index<D> start, Index<D> goal,
                                      const DistributedOptions& options);

/// Writes V as one float64 C-order .npy, byte for byte what write_npy writes for the whole
/// field: rank 0 the header, every rank its owned rows at their offset (MPI-IO, collective).
/// Error(kIo) on every rank if the file cannot be written.
template <int D>
void write_potential_npy(const std::filesystem::path& path, const BandPotential<D>& potential,
                         MPI_Comm comm);

/// The path traced across the bands (trace_band_path).
template <int D>
struct BandPath {
  std::vector<Vec<D>> points;  ///< world metres, first the start; on rank 0 only (empty elsewhere)
  TraceStatus status = TraceStatus::kLookAhead;
  long rk4_steps = 0;
  long slide_steps = 0;
  long fallback_steps = 0;  ///< cell-to-cell steps of the band-local descent
  int handoffs = 0;         ///< band crossings: one MPI_Bcast of the trace's state each

  bool reached_goal() const { return status == TraceStatus::kReachedGoal; }
};

/// Traces the path from `start` to `goal` (world metres) with no rank holding more than its band
/// + halo (docs/distributed.md, "The path"): the owner of the point's row traces on its band
/// (detail::trace_leg: BasicPathTracer's streamline and stall rule; on a stall a band-local
/// descent in place of the descent tree) until the point leaves its rows, then broadcasts the
/// trace's state and the next owner. Only the points are gathered, on rank 0. Collective over
/// `comm`; an error of the owner (kInvalidProblem for a start not admissible, kInternal for a
/// trace that cannot go on) is thrown on every rank. Borrows potential.v and .state for the
/// trace and gives them back.
template <int D>
BandPath<D> trace_band_path(BandPotential<D>& potential, const Vec<D>& start, const Vec<D>& goal,
                            const TraceOptions& options, MPI_Comm comm);

/// Runs after a step that may have thrown on some ranks only: every rank learns whether any rank
/// failed, and if so throws the ghpf::Error of the lowest such rank (its code and message), so
/// all exit alike and none waits in a later collective. `local` is this rank's error or null.
void agree_on_error(MPI_Comm comm, const Error* local);

/// Runs f(), then agree_on_error: f must not enter a collective that a failing rank would skip.
/// std::bad_alloc becomes Error(kTooLarge), other exceptions Error(kInternal).
template <class F>
void collectively(MPI_Comm comm, F&& f) {
  std::string message;
  ErrorCode code = ErrorCode::kInternal;
  bool failed = false;
  try {
    f();
  } catch (const Error& e) {
    failed = true;
    code = e.code();
    message = e.what();
  } catch (const std::bad_alloc&) {
    failed = true;
    code = ErrorCode::kTooLarge;
    message = "out of memory";
  } catch (const std::exception& e) {
    failed = true;
    message = std::string("internal error: ") + e.what();
  }
  const Error local(code, message);
  agree_on_error(comm, failed ? &local : nullptr);
}

/// Peak resident memory of this process (VmHWM), bytes; 0 where unknown.
std::uint64_t peak_rss_bytes();

}  // namespace ghpf::distributed
