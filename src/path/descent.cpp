// SPDX-License-Identifier: Apache-2.0
#include "path/descent.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "ghpf/error.hpp"

namespace ghpf::detail {

namespace {

template <int D>
bool admissible(const BasicPotential<D>& p, const Index<D>& c) {
  return p.state.geometry().contains(c) && is_admissible(p.state[c]);
}

// Calls f(n, offset) for each of the 3^D - 1 neighbours n of c, the last axis outermost.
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
  // Every cell of the bounding box: the corners of the box are the cells that differ from
  // `from` in any subset of the moved axes.
  const int corners = 1 << D;
  for (int mask = 1; mask < corners; ++mask) {
    Index<D> c = from;
    for (int axis = 0; axis < D; ++axis) {
      if (mask & (1 << axis)) c[axis] = to[axis];
    }
    if (!admissible(potential, c)) return false;
  }
  return true;
}

template <int D>
std::vector<Index<D>> descent_path(const BasicPotential<D>& potential, const Index<D>& from,
                                   double below, bool to_goal) {
  const Geometry<D>& g = potential.state.geometry();
  const std::vector<double>& v = potential.v.storage();
  struct Node {
    double ridge;
    double length;
    std::size_t parent;
    bool done;
  };
  struct Entry {
    double ridge;
    double length;
    std::size_t cell;
    bool operator>(const Entry& o) const {
      return ridge != o.ridge ? ridge > o.ridge : length > o.length;
    }
  };
  std::unordered_map<std::size_t, Node> nodes;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const std::size_t origin = g.index(from);
  const std::size_t goal = g.index(potential.goal);
  nodes[origin] = {v[origin], 0.0, origin, false};
  heap.push({v[origin], 0.0, origin});
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    Node& node = nodes[e.cell];
    if (node.done) continue;
    node.done = true;
    const bool target = e.cell == goal || (!to_goal && e.cell != origin && v[e.cell] < below);
    if (target) {
      std::vector<Index<D>> path;
      for (std::size_t c = e.cell; c != origin; c = nodes[c].parent) {
        path.push_back(g.cell_of_index(c));
      }
      std::reverse(path.begin(), path.end());
      return path;
    }
    const Index<D> c = g.cell_of_index(e.cell);
    for_each_neighbour(c, [&](const Index<D>& n, const Index<D>& offset) {
      if (!admissible(potential, n) || !move_is_clear(potential, c, n)) return;
      const std::size_t d = g.index(n);
      int moved = 0;
      for (int axis = 0; axis < D; ++axis) moved += offset[axis] * offset[axis];
      const double ridge = std::max(e.ridge, v[d]);
      const double length = e.length + std::sqrt(static_cast<double>(moved));
      const auto [it, fresh] = nodes.try_emplace(d, Node{ridge, length, e.cell, false});
      Node& m = it->second;
      if (!fresh) {
        if (m.done || !(ridge < m.ridge || (ridge == m.ridge && length < m.length))) return;
        m = {ridge, length, e.cell, false};
      }
      heap.push({ridge, length, d});
    });
  }
  throw Error(ErrorCode::kInternal, std::string("descent search found no lower ") +
                                        kCellWord<D> + " from an admissible one");
}

template bool move_is_clear<2>(const BasicPotential<2>&, const Index<2>&, const Index<2>&);
template bool move_is_clear<3>(const BasicPotential<3>&, const Index<3>&, const Index<3>&);
template std::vector<Index<2>> descent_path<2>(const BasicPotential<2>&, const Index<2>&, double,
                                               bool);
template std::vector<Index<3>> descent_path<3>(const BasicPotential<3>&, const Index<3>&, double,
                                               bool);

}  // namespace ghpf::detail
