// SPDX-License-Identifier: Apache-2.0
#include "path/descent.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>

namespace ghpf::detail {

namespace {

template <int D>
bool admissible(const BasicPotential<D>& p, const Index<D>& c) {
  return p.state.geometry().contains(c) && is_admissible(p.state[c]);
}

// Calls f(n, offset) for each of the 3^D - 1 neighbours n of c, the first axis innermost.
template <int D, class F>
void for_each_neighbour(const Index<D>& c, F&& f) {
  Index<D> offset{};
  for (int axis = 0; axis < D; ++axis) offset[axis] = -1;
  while (true) {
    bool zero = true;
    Index<D> n = c;
    for (int axis = 0; axis < D; ++axis) {
      n[axis] += offset[axis];
      zero = zero && offset[axis] == 0;
    }
    if (!zero) f(n, offset);
    int axis = 0;
    while (axis < D && offset[axis] == 1) offset[axis++] = -1;
    if (axis == D) return;
    ++offset[axis];
  }
}

}  // namespace

template <int D>
bool move_is_clear(const BasicPotential<D>& potential, const Index<D>& from, const Index<D>& to) {
  // Every cell of the bounding box: the cells that take `to`'s coordinate on any subset of the
  // axes and `from`'s on the others.
  for (int mask = 1; mask < (1 << D); ++mask) {
    Index<D> c = from;
    for (int axis = 0; axis < D; ++axis) {
      if (mask & (1 << axis)) c[axis] = to[axis];
    }
    if (!admissible(potential, c)) return false;
  }
  return true;
}

// One of the 3^D - 1 moves out of a cell, in for_each_neighbour's order: its offset, its step
// in the cell index, its length, and the index steps of the other cells of its bounding box
// (the cells move_is_clear checks besides the target).
template <int D>
struct Move {
  Index<D> offset{};
  std::ptrdiff_t step = 0;
  double length = 0.0;
  int box_cells = 0;
  std::ptrdiff_t box[(1 << D) - 2] = {};
};

template <int D>
std::vector<Move<D>> moves_of(const Geometry<D>& g) {
  std::vector<Move<D>> moves;
  for_each_neighbour(Index<D>{}, [&](const Index<D>&, const Index<D>& offset) {
    Move<D> m;
    m.offset = offset;
    int moved = 0;
    for (int axis = 0; axis < D; ++axis) {
      m.step += offset[axis] * static_cast<std::ptrdiff_t>(g.stride(axis));
      moved += offset[axis] * offset[axis];
    }
    m.length = moved == 1 ? 1.0 : std::sqrt(static_cast<double>(moved));
    // The proper, nonempty subsets of the moved axes: the box's cells other than both ends.
    int axes[D];
    int count = 0;
    for (int axis = 0; axis < D; ++axis) {
      if (offset[axis] != 0) axes[count++] = axis;
    }
    for (int mask = 1; mask + 1 < (1 << count); ++mask) {
      std::ptrdiff_t step = 0;
      for (int b = 0; b < count; ++b) {
        if (mask & (1 << b))
          step += offset[axes[b]] * static_cast<std::ptrdiff_t>(g.stride(axes[b]));
      }
      m.box[m.box_cells++] = step;
    }
    moves.push_back(m);
  });
  return moves;
}

template <int D>
std::vector<std::int64_t> build_descent_tree(const BasicPotential<D>& potential) {
  const Geometry<D>& g = potential.v.geometry();
  const std::vector<double>& v = potential.v.storage();
  const std::size_t n = g.cell_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> ridge(n, kInf);
  std::vector<double> length(n, kInf);
  std::vector<std::int64_t> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0);
  // The roles read once into a byte a cell, and each move's index steps computed once: the
  // loop below then tests a move with a few loads instead of rebuilding cell indices. The
  // moves, their order and every comparison are move_is_clear's and for_each_neighbour's, and
  // the heap sees the same pushes in the same order, so the tree is the same.
  std::vector<std::uint8_t> open(n);
  for (std::size_t c = 0; c < n; ++c) open[c] = is_admissible(potential.state.storage()[c]);
  const std::vector<Move<D>> moves = moves_of(g);

  struct Entry {
    double ridge;
    double length;
    std::size_t cell;
    bool operator>(const Entry& o) const {
      return ridge != o.ridge ? ridge > o.ridge : length > o.length;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const std::size_t goal = g.index(potential.goal);
  ridge[goal] = v[goal];
  length[goal] = 0.0;
  parent[goal] = static_cast<std::int64_t>(goal);
  heap.push({ridge[goal], 0.0, goal});
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if (done[e.cell]) continue;
    done[e.cell] = 1;
    const Index<D> c = g.cell_of_index(e.cell);
    for (const Move<D>& move : moves) {
      // Inside the grid: every coordinate of the target (then every cell of its box is too).
      bool inside = true;
      for (int axis = 0; axis < D; ++axis) {
        const int t = c[axis] + move.offset[axis];
        inside = inside && t >= 0 && t < g.extent(axis);
      }
      if (!inside) continue;
      const std::size_t k = e.cell + static_cast<std::size_t>(move.step);
      if (!open[k]) continue;
      bool clear = true;
      for (int b = 0; b < move.box_cells; ++b) {
        clear = clear && open[e.cell + static_cast<std::size_t>(move.box[b])];
      }
      if (!clear || done[k]) continue;
      const double r = std::max(e.ridge, v[k]);
      const double len = e.length + move.length;
      if (r < ridge[k] || (r == ridge[k] && len < length[k])) {
        ridge[k] = r;
        length[k] = len;
        parent[k] = static_cast<std::int64_t>(e.cell);
        heap.push({r, len, k});
      }
    }
  }
  return parent;
}

template bool move_is_clear<2>(const BasicPotential<2>&, const Index<2>&, const Index<2>&);
template bool move_is_clear<3>(const BasicPotential<3>&, const Index<3>&, const Index<3>&);
template std::vector<std::int64_t> build_descent_tree<2>(const BasicPotential<2>&);
template std::vector<std::int64_t> build_descent_tree<3>(const BasicPotential<3>&);

}  // namespace ghpf::detail
