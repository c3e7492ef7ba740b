// SPDX-License-Identifier: Apache-2.0
// The exact least-risk reference: the cheapest path on the 16-connected cell graph, every edge
// scored by the evaluator's own segment integral of ds / P (eq. 5).
#pragma once

#include <array>
#include <vector>

#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/grid/grid.hpp"

namespace ghpf::baselines {

/// One of the 16 moves between cell centres: the 8 of grid_graph.hpp and the 8 knight moves
/// (+-1, +-2), (+-2, +-1). `cells` are the cells the straight centre-to-centre segment crosses
/// (offsets from the cell moved from) with the length inside each, in cells, from
/// segment_pieces (metrics.hpp); a diagonal crosses its two end cells only (through the shared
/// corner), a knight move four cells.
struct LongMove {
  int di = 0;
  int dj = 0;
  struct Piece {
    int di = 0;
    int dj = 0;
    double length = 0.0;
  };
  std::vector<Piece> cells;
};

/// The 16 moves, in a fixed order.
const std::array<LongMove, 16>& long_moves();

/// The risk of the straight segment between the centres of c and c + m (metres), exactly as
/// evaluate_path scores it; infinity if any cell it crosses has P = 0 or lies outside the map,
/// or if m is a diagonal whose side cells are not both passable (no corner cutting, as A* and
/// the tracer's fallback).
double long_move_cost(const FitnessMap& p, CellIndex c, const LongMove& m);

/// The least-risk path from start to goal on the 16-connected graph (A* with the Euclidean
/// distance as heuristic: admissible since 1/P >= 1; consistent since every edge costs at least
/// its length). `cost` is the risk of the cell-centre polyline, which evaluate_path of
/// world_path(cells, centre of start, centre of goal) reproduces to rounding. Never crosses a
/// P = 0 cell. O(N log N) for N cells. Throws Error(kInvalidProblem) for bad endpoints
/// (check_problem), Error(kNoPath) if the goal cannot be reached.
GridPath least_risk(const FitnessMap& p, CellIndex start, CellIndex goal);

}  // namespace ghpf::baselines
