// SPDX-License-Identifier: Apache-2.0
// Internal header: the fallback of the tracer, a descent tree on the cell graph that reaches the
// goal from every admissible cell. It cannot stall.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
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

/// build_descent_tree's Dijkstra, run only as far as the cells asked for: parent(c) settles
/// cells in the full build's order until c is settled, and a settled cell's parent is final (it
/// and every cell on its way to the goal settled before it), so each answer is the full tree's.
/// A trace that stalls near the goal pays for the cells below it only. Keeps a reference to
/// `potential`; holds 26 bytes a cell and the heap until every cell is settled, 9 after.
template <int D>
class DescentTree {
 public:
  explicit DescentTree(const BasicPotential<D>& potential);
  /// The next cell from c towards the goal (the goal for the goal); -1 for a cell that is not
  /// admissible.
  std::int64_t parent(std::size_t c);
  /// Settles every cell: the whole tree, build_descent_tree's.
  const std::vector<std::int64_t>& complete();

 private:
  struct Entry {
    double ridge;
    double length;
    std::size_t cell;
    bool operator>(const Entry& o) const {
      return ridge != o.ridge ? ridge > o.ridge : length > o.length;
    }
  };
  struct Move {
    Index<D> offset{};
    std::ptrdiff_t step = 0;
    double length = 0.0;
    int box_cells = 0;
    std::ptrdiff_t box[(1 << D) - 2] = {};
  };
  // Pops the heap until `until` is settled, or until it is empty (kAll: every cell).
  static constexpr std::size_t kAll = static_cast<std::size_t>(-1);
  void settle(std::size_t until);

  const BasicPotential<D>* potential_;
  std::vector<double> ridge_;
  std::vector<double> length_;
  std::vector<std::int64_t> parent_;
  std::vector<std::uint8_t> done_;
  std::vector<std::uint8_t> open_;
  std::vector<Move> moves_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap_;
};

}  // namespace ghpf::detail
