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

template <int D>
DescentTree<D>::DescentTree(const BasicPotential<D>& potential) : potential_(&potential) {
  const Geometry<D>& g = potential.v.geometry();
  const std::size_t n = g.cell_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ridge_.assign(n, kInf);
  length_.assign(n, kInf);
  parent_.assign(n, -1);
  done_.assign(n, 0);
  // The roles read once into a byte a cell, and each move's index steps computed once: settle()
  // then tests a move with a few loads instead of rebuilding cell indices. The moves, their
  // order (for_each_neighbour's) and every test (move_is_clear's: the target and the other
  // cells of the move's bounding box) are those of the first implementation, and the heap sees
  // the same pushes in the same order, so the tree is the same.
  open_.resize(n);
  for (std::size_t c = 0; c < n; ++c) open_[c] = is_admissible(potential.state.storage()[c]);
  for_each_neighbour(Index<D>{}, [&](const Index<D>&, const Index<D>& offset) {
    Move m;
    m.offset = offset;
    int moved = 0;
    int axes[D];
    int count = 0;
    for (int axis = 0; axis < D; ++axis) {
      m.step += offset[axis] * static_cast<std::ptrdiff_t>(g.stride(axis));
      moved += offset[axis] * offset[axis];
      if (offset[axis] != 0) axes[count++] = axis;
    }
    m.length = moved == 1 ? 1.0 : std::sqrt(static_cast<double>(moved));
    // The proper, nonempty subsets of the moved axes: the box's cells other than both ends.
    for (int mask = 1; mask + 1 < (1 << count); ++mask) {
      std::ptrdiff_t step = 0;
      for (int b = 0; b < count; ++b) {
        if (mask & (1 << b)) {
          step += offset[axes[b]] * static_cast<std::ptrdiff_t>(g.stride(axes[b]));
        }
      }
      m.box[m.box_cells++] = step;
    }
    moves_.push_back(m);
  });
  const std::size_t goal = g.index(potential.goal);
  ridge_[goal] = potential.v.storage()[goal];
  length_[goal] = 0.0;
  parent_[goal] = static_cast<std::int64_t>(goal);
  heap_.push({ridge_[goal], 0.0, goal});
}

template <int D>
void DescentTree<D>::settle(std::size_t until) {
  const Geometry<D>& g = potential_->v.geometry();
  const std::vector<double>& v = potential_->v.storage();
  while (!heap_.empty() && (until == kAll || !done_[until])) {
    const Entry e = heap_.top();
    heap_.pop();
    if (done_[e.cell]) continue;
    done_[e.cell] = 1;
    const Index<D> c = g.cell_of_index(e.cell);
    for (const Move& move : moves_) {
      // Inside the grid: every coordinate of the target (then every cell of its box is too).
      bool inside = true;
      for (int axis = 0; axis < D; ++axis) {
        const int t = c[axis] + move.offset[axis];
        inside = inside && t >= 0 && t < g.extent(axis);
      }
      if (!inside) continue;
      const std::size_t k = e.cell + static_cast<std::size_t>(move.step);
      if (!open_[k]) continue;
      bool clear = true;
      for (int b = 0; b < move.box_cells; ++b) {
        clear = clear && open_[e.cell + static_cast<std::size_t>(move.box[b])];
      }
      if (!clear || done_[k]) continue;
      const double r = std::max(e.ridge, v[k]);
      const double len = e.length + move.length;
      if (r < ridge_[k] || (r == ridge_[k] && len < length_[k])) {
        ridge_[k] = r;
        length_[k] = len;
        parent_[k] = static_cast<std::int64_t>(e.cell);
        heap_.push({r, len, k});
      }
    }
  }
  if (heap_.empty()) {
    // Every reachable cell is settled: only the tree is needed from here on.
    std::vector<double>().swap(ridge_);
    std::vector<double>().swap(length_);
    std::vector<std::uint8_t>().swap(open_);
    decltype(heap_)().swap(heap_);
  }
}

template <int D>
std::int64_t DescentTree<D>::parent(std::size_t c) {
  // A cell the Dijkstra never reaches (not admissible, or cut off) is answered once the heap
  // runs dry, as the full build answers it: -1.
  if (!done_.empty() && !done_[c] && !heap_.empty()) settle(c);
  return parent_[c];
}

template <int D>
const std::vector<std::int64_t>& DescentTree<D>::complete() {
  settle(kAll);
  return parent_;
}

template <int D>
std::vector<std::int64_t> build_descent_tree(const BasicPotential<D>& potential) {
  DescentTree<D> tree(potential);
  return std::vector<std::int64_t>(tree.complete());
}

template bool move_is_clear<2>(const BasicPotential<2>&, const Index<2>&, const Index<2>&);
template bool move_is_clear<3>(const BasicPotential<3>&, const Index<3>&, const Index<3>&);
template std::vector<std::int64_t> build_descent_tree<2>(const BasicPotential<2>&);
template std::vector<std::int64_t> build_descent_tree<3>(const BasicPotential<3>&);
template class DescentTree<2>;
template class DescentTree<3>;

}  // namespace ghpf::detail
