// SPDX-License-Identifier: Apache-2.0
// Internal header: the pieces of solve_potential that the other settings share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ghpf/potential/potential.hpp"

namespace ghpf::detail {

/// Error(kUsage) for gamma outside [1, kMaxGamma] or a floor outside [0, 1].
void check_conductivity_options(double gamma, double floor);

/// Error(kInvalidProblem) naming `what` if c is outside the grid or sigma(c) = 0.
template <int D>
void check_endpoint(const Fitness<D>& sigma, Index<D> c, const char* what);

/// Cells reachable from `from` through faces of positive conductance (4- / 6-connected): 1,
/// else 0.
template <int D>
std::vector<std::uint8_t> reachable(const Geometry<D>& g, const FaceConductances& f, Index<D> from);

/// Sets out.state from `connected` (reachable's mark): connected cells active, other cells with
/// sigma > 0 excluded, the rest forbidden; counts each role into out.
template <int D>
void assign_cell_states(const Fitness<D>& sigma, const std::vector<std::uint8_t>& connected,
                        BasicPotential<D>& out);

/// Error(kNotConverged) with the solver's figures unless `report` converged.
void require_converged(const SolveReport& report, const PotentialOptions& options);

}  // namespace ghpf::detail
