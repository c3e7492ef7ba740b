// SPDX-License-Identifier: Apache-2.0
// The 8-connected cell graph the grid baselines search: moves, edge costs, problem checks.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::baselines {

/// One of the 8 moves from a cell; `length` in cells (1 or sqrt 2).
struct Move {
  int di = 0;
  int dj = 0;
  double length = 1.0;
};

/// The 8 moves, orthogonal first (east, north, west, south), then the diagonals.
const std::array<Move, 8>& moves();

/// A cell is passable when P > 0; cells outside the map are not.
inline bool passable(const FitnessMap& p, CellIndex c) {
  return p.geometry().contains(c) && p[c] > 0.0;
}

/// Whether the move m from passable cell c is allowed: the target is passable and, for a
/// diagonal, both side cells are too (no corner cutting: the MovingAI rule, Sturtevant 2012).
bool move_allowed(const FitnessMap& p, CellIndex c, const Move& m);

/// Cost of the straight edge between the centres of two neighbouring passable cells: its length
/// in metres times the mean of 1/P of the two cells. That is exactly the risk integral of eq. (5)
/// along the edge, since half of it lies in each cell (a diagonal crosses only the shared corner).
inline double edge_cost(const FitnessMap& p, CellIndex a, CellIndex b, double length_cells) {
  return p.geometry().resolution * length_cells * 0.5 * (1.0 / p[a] + 1.0 / p[b]);
}

/// Lower bound on the cost between two cells: the octile distance in metres (P <= 1, so 1/P >= 1
/// everywhere): admissible and consistent for every map, also after cells change.
double octile_distance(const GridGeometry& g, CellIndex a, CellIndex b);

/// Throws Error(kInvalidProblem) if start or goal is outside the map or forbidden (P = 0), or
/// both are the same cell, with the same wording as solve_potential.
void check_problem(const FitnessMap& p, CellIndex start, CellIndex goal);

/// Error(kNoPath) naming the cells and the planner: the one way every planner says "no path".
[[noreturn]] void throw_no_path(const char* planner, CellIndex start, CellIndex goal);

/// A path on the cell graph from start to goal (both included) and its cost (eq. 5 along the
/// cell-centre polyline, metres).
struct GridPath {
  std::vector<CellIndex> cells;
  double cost = 0.0;
  std::size_t expanded = 0;  ///< cells taken off the open list
};

/// The world polyline of a cell path: the start point, the centres of all cells of the path,
/// the goal point. Every segment stays inside a cell or joins two neighbouring centres, so it
/// crosses no cell outside the path. Repeated points are dropped.
std::vector<Vec2> world_path(const GridGeometry& g, std::span<const CellIndex> cells, Vec2 start,
                             Vec2 goal);

/// Sum of edge_cost along a cell path (for checks).
double path_cost(const FitnessMap& p, std::span<const CellIndex> cells);

}  // namespace ghpf::baselines
