// SPDX-License-Identifier: Apache-2.0
// Internal header: the pieces of solve_potential that the other settings share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ghpf/potential.hpp"

namespace ghpf::detail {

/// "(i, j)" for messages.
std::string cell_text(CellIndex c);

/// Error(kInvalidProblem) naming `what` if c is outside the map or P(c) = 0.
void check_endpoint(const GridGeometry& g, const FitnessMap& p, CellIndex c, const char* what);

/// Cells reachable from `from` through faces of positive conductance (4-connected): 1, else 0.
std::vector<std::uint8_t> reachable(const GridGeometry& g, const FaceConductances& f,
                                    CellIndex from);

/// Sets out.state from `connected` (reachable's mark): connected cells active, other P > 0
/// cells excluded, the rest forbidden; counts each role into out.
void assign_cell_states(const FitnessMap& p, const std::vector<std::uint8_t>& connected,
                        Potential& out);

}  // namespace ghpf::detail
