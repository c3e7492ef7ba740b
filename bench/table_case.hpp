// SPDX-License-Identifier: Apache-2.0
// One cell of the solver table, run inside its own process (solver_table.cpp) so that its peak
// memory is its own.
#pragma once

#include <cstddef>
#include <string>

#include "ghpf/solver/solver.hpp"
#include "table_maps.hpp"

namespace ghpf::bench {

struct CaseResult {
  int iterations = 0;
  bool converged = false;
  double setup_seconds = 0.0;
  double solve_seconds = 0.0;
  double solver_residual = 0.0;       ///< relative residual the solver reports
  double independent_residual = 0.0;  ///< relative residual recomputed from P and V alone
  std::size_t cells = 0;
  /// Resident memory the solve added at its peak over what the map, faces, cell states and the
  /// assembled system already held (VmHWM after the solve minus VmRSS before it, with the
  /// high-water mark reset just before; Linux /proc/self/clear_refs). -1 if not measurable.
  double solver_bytes = -1.0;
};

/// Builds the problem, assembles eq. (10) as solve_potential does, solves it from x0 = 0 with
/// `params`, and checks the result independently. A tiny solve first starts the solver's
/// one-time runtime (MPI for hypre), which is neither timed nor counted.
CaseResult run_case(TableKind kind, int n, const std::string& solver, const SolverParams& params,
                    const MapSources& sources);

/// The same on an n^3 volume (make_volume_problem), assembled as the volume solve_potential does.
CaseResult run_volume_case(TableKind kind, int n, const std::string& solver,
                           const SolverParams& params);

}  // namespace ghpf::bench
