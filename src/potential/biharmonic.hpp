// SPDX-License-Identifier: Apache-2.0
// Internal header: the biharmonic setting's 13-point system and its solve.
#pragma once

#include <span>

#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"

namespace ghpf::detail {

/// Solves del^4 V = 0 at the kActive cells of `state` with V = 0 at the kSink and V = 1 at every
/// other cell and beyond the map edge (docs/settings.md). Writes V at the active cells of x
/// (size nx * ny; other entries untouched). Error(kUsage) for a solver other than "mg",
/// kTooLarge, kCancelled; returns converged = false at the iteration limit.
SolveReport solve_biharmonic(const Field<CellState>& state, const PotentialOptions& options,
                             const SolveControl& control, std::span<double> x);

}  // namespace ghpf::detail
