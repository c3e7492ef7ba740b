// SPDX-License-Identifier: Apache-2.0
// Internal header: the fallback of the tracer, a descent tree on the cell graph that reaches the
// goal from every admissible cell. It cannot stall.
#pragma once

#include <cstdint>
#include <vector>

#include "ghpf/potential/potential.hpp"

namespace ghpf::detail {

/// True if the straight move from cell `from` to its neighbour `to` (8- / 26-connected) stays
/// inside admissible cells: every cell of the move's bounding box is admissible (MovingAI's
/// rule), so the move cuts no corner or edge of a wall.
template <int D>
bool move_is_clear(const BasicPotential<D>& potential, const Index<D>& from, const Index<D>& to);

/// parent[c] is the next cell from c towards the goal over clear moves (move_is_clear). Built by
/// a Dijkstra from the goal ordered by (max V along the path, length): every path follows the
/// lowest ridge of V to the goal, which in exact arithmetic is a monotone descent (discrete
/// maximum principle), and where V is flat (dead ends) it takes the shortest way out.
/// parent[goal] = goal; -1 for cells that are not admissible. Memory: 25 bytes a cell while it
/// is built (after the solve has freed its own), 8 kept.
template <int D>
std::vector<std::int64_t> build_descent_tree(const BasicPotential<D>& potential);

}  // namespace ghpf::detail
