// SPDX-License-Identifier: Apache-2.0
#include "path/descent.hpp"

#include <cmath>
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
std::vector<std::int64_t> build_descent_tree(const BasicPotential<D>& potential) {
  const Geometry<D>& g = potential.v.geometry();
  const std::vector<double>& v = potential.v.storage();
  const std::size_t n = g.cell_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> ridge(n, kInf);
  std::vector<double> length(n, kInf);
  std::vector<std::int64_t> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0);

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
    for_each_neighbour(c, [&](const Index<D>& m, const Index<D>& offset) {
      if (!admissible(potential, m) || !move_is_clear(potential, c, m)) return;
      const std::size_t k = g.index(m);
      if (done[k]) return;
      int moved = 0;
      for (int axis = 0; axis < D; ++axis) moved += offset[axis] * offset[axis];
      const double r = std::max(e.ridge, v[k]);
      const double len = e.length + (moved == 1 ? 1.0 : std::sqrt(static_cast<double>(moved)));
      if (r < ridge[k] || (r == ridge[k] && len < length[k])) {
        ridge[k] = r;
        length[k] = len;
        parent[k] = static_cast<std::int64_t>(e.cell);
        heap.push({r, len, k});
      }
    });
  }
  return parent;
}

template bool move_is_clear<2>(const BasicPotential<2>&, const Index<2>&, const Index<2>&);
template bool move_is_clear<3>(const BasicPotential<3>&, const Index<3>&, const Index<3>&);
template std::vector<std::int64_t> build_descent_tree<2>(const BasicPotential<2>&);
template std::vector<std::int64_t> build_descent_tree<3>(const BasicPotential<3>&);

}  // namespace ghpf::detail
