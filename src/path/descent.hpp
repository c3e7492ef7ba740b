// SPDX-License-Identifier: Apache-2.0
// Internal header: the fallback of the tracer, a descent search on the cell graph.
#pragma once

#include <vector>

#include "ghpf/potential/potential.hpp"

namespace ghpf::detail {

/// True if the straight move from cell `from` to its neighbour `to` (8- / 26-connected) stays
/// inside admissible cells: every cell of the move's bounding box is admissible (MovingAI's
/// rule), so the move cuts no corner or edge of a wall.
template <int D>
bool move_is_clear(const BasicPotential<D>& potential, const Index<D>& from, const Index<D>& to);

/// The cells after `from` of a path to the first cell with V < `below` (or to the goal when
/// `to_goal`), found by a Dijkstra from `from` ordered by (max V on the way, length) over clear
/// moves. By the discrete maximum principle every admissible cell has such a path (the goal has
/// V = 0), along the lowest ridge of V; on a plateau (flat V in a dead end) it is the shortest
/// way out. Only the cells the search reaches are stored. Error(kInternal) if none is found.
template <int D>
std::vector<Index<D>> descent_path(const BasicPotential<D>& potential, const Index<D>& from,
                                   double below, bool to_goal);

}  // namespace ghpf::detail
