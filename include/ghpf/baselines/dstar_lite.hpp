// SPDX-License-Identifier: Apache-2.0
// D* Lite (Koenig & Likhachev 2002): A*-quality paths repaired incrementally after the map
// changes, the modern form of the paper's D* benchmark (Fig. 14-16).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/grid/grid.hpp"

namespace ghpf::baselines {

/// A new value of P for one cell.
struct CellChange {
  CellIndex cell;
  double fitness = 0.0;  ///< in [0, 1]; 0 = forbidden
};

/// Searches backwards from the goal on the same graph and costs as astar() (8-connected, no
/// corner cutting, edge = length x mean 1/P), keeping its g/rhs values between calls so that a
/// replan after a few cell changes touches only the cells whose cost-to-goal changed.
class DStarLite {
 public:
  /// Copies the map. Throws Error(kInvalidMap) for P outside [0, 1], Error(kInvalidProblem) for
  /// bad endpoints (check_problem).
  DStarLite(FitnessMap p, CellIndex start, CellIndex goal);

  /// Computes (first call) or repairs the cheapest path from the current start. Throws
  /// Error(kNoPath) if the goal cannot be reached, Error(kInvalidProblem) if the start has become
  /// forbidden. GridPath::expanded counts this call's expansions only.
  GridPath plan();

  /// Changes P of some cells (Error(kInvalidMap) for a value outside [0, 1], Error(kInvalidProblem)
  /// for a cell outside the map); the next plan() repairs the path.
  void update_cells(std::span<const CellChange> changes);

  /// The robot moved: the next plan() starts from `start` (a passable cell).
  void move_start(CellIndex start);

  const FitnessMap& fitness() const { return p_; }
  CellIndex start() const { return start_; }
  CellIndex goal() const { return goal_; }

 private:
  using Key = std::pair<double, double>;

  Key key(std::size_t k) const;
  double h(std::size_t k) const;
  double best_rhs(std::size_t k) const;
  void update_vertex(std::size_t k);
  void compute_shortest_path();
  std::vector<std::size_t> in_map_neighbours(std::size_t k) const;

  FitnessMap p_;
  CellIndex start_;
  CellIndex goal_;
  CellIndex last_start_;
  double km_ = 0.0;
  std::vector<double> g_;
  std::vector<double> rhs_;
  std::vector<Key> queued_key_;                    ///< the key a cell is queued with
  std::vector<std::uint8_t> in_queue_;             ///< whether the cell is on the open list
  std::vector<std::pair<Key, std::size_t>> heap_;  ///< min-heap, stale entries skipped lazily
  std::size_t expanded_ = 0;
};

}  // namespace ghpf::baselines
