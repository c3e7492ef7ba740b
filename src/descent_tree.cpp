// SPDX-License-Identifier: Apache-2.0
#include "descent_tree.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace ghpf::detail {

std::vector<std::int64_t> build_descent_tree(const Potential& potential) {
  const GridGeometry& g = potential.v.geometry();
  const auto& state = potential.state;
  const auto& v = potential.v;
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
  ridge[goal] = v.storage()[goal];
  length[goal] = 0.0;
  parent[goal] = static_cast<std::int64_t>(goal);
  heap.push({ridge[goal], 0.0, goal});
  auto admissible = [&](int i, int j) { return g.contains({i, j}) && is_admissible(state(i, j)); };
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if (done[e.cell]) continue;
    done[e.cell] = 1;
    const CellIndex c = g.cell_of_index(e.cell);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int i = c.i + di;
        const int j = c.j + dj;
        if (!admissible(i, j)) continue;
        if (di != 0 && dj != 0 && (!admissible(c.i + di, c.j) || !admissible(c.i, c.j + dj)))
          continue;
        const std::size_t k = g.index(i, j);
        if (done[k]) continue;
        const double r = std::max(e.ridge, v.storage()[k]);
        const double len = e.length + ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
        if (r < ridge[k] || (r == ridge[k] && len < length[k])) {
          ridge[k] = r;
          length[k] = len;
          parent[k] = static_cast<std::int64_t>(e.cell);
          heap.push({r, len, k});
        }
      }
    }
  }
  return parent;
}

}  // namespace ghpf::detail
