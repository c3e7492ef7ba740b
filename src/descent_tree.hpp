// SPDX-License-Identifier: Apache-2.0
// Internal header: a descent tree on the cell graph that reaches the goal from every admissible
// cell. The fallback of the path tracer: it cannot stall.
#pragma once

#include <cstdint>
#include <vector>

#include "ghpf/potential.hpp"

namespace ghpf::detail {

/// parent[c] is the next cell from c towards the goal (8-connected, a diagonal only where both
/// side cells are admissible, so no corner is cut). Built by a Dijkstra from the goal ordered by
/// (max V along the path, length): every path follows the lowest ridge of V to the goal, which
/// in exact arithmetic is a monotone descent (discrete maximum principle), and where V is flat
/// (dead ends) it takes the shortest way out. parent[goal] = goal; -1 for non-admissible cells.
std::vector<std::int64_t> build_descent_tree(const Potential& potential);

}  // namespace ghpf::detail
