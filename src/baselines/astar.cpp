// SPDX-License-Identifier: Apache-2.0
#include "ghpf/baselines/astar.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace ghpf::baselines {

GridPath astar(const FitnessMap& p, CellIndex start, CellIndex goal) {
  check_problem(p, start, goal);
  const GridGeometry& g = p.geometry();
  const double max_p = *std::max_element(p.storage().begin(), p.storage().end());
  const double h_scale = 1.0 / max_p;  // cheapest cost per metre anywhere on this map
  const auto h = [&](CellIndex c) { return h_scale * octile_distance(g, c, goal); };

  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(g.cell_count(), kInf);
  std::vector<std::int64_t> parent(g.cell_count(), -1);
  std::vector<std::uint8_t> closed(g.cell_count(), 0);
  // (f, g) ordered: among equal f, the deeper node first (fewer re-expansions on open ground).
  using Entry = std::pair<std::pair<double, double>, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;

  const std::size_t s = g.index(start);
  const std::size_t t = g.index(goal);
  cost[s] = 0.0;
  open.push({{h(start), -0.0}, s});
  GridPath out;
  while (!open.empty()) {
    const std::size_t k = open.top().second;
    open.pop();
    if (closed[k]) continue;  // a stale entry: k was reached more cheaply since
    closed[k] = 1;
    ++out.expanded;
    if (k == t) break;
    const CellIndex c = g.cell_of_index(k);
    for (const Move& m : moves()) {
      if (!move_allowed(p, c, m)) continue;
      const CellIndex n{c.i + m.di, c.j + m.dj};
      const std::size_t kn = g.index(n);
      if (closed[kn]) continue;
      const double candidate = cost[k] + edge_cost(p, c, n, m.length);
      if (candidate < cost[kn]) {
        cost[kn] = candidate;
        parent[kn] = static_cast<std::int64_t>(k);
        open.push({{candidate + h(n), -candidate}, kn});
      }
    }
  }
  if (!closed[t]) throw_no_path("A*", start, goal);
  for (std::int64_t k = static_cast<std::int64_t>(t); k >= 0; k = parent[k]) {
    out.cells.push_back(g.cell_of_index(static_cast<std::size_t>(k)));
  }
  std::reverse(out.cells.begin(), out.cells.end());
  out.cost = cost[t];
  return out;
}

}  // namespace ghpf::baselines
