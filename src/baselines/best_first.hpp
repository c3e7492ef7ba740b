// SPDX-License-Identifier: Apache-2.0
// Internal header: the A* loop that the graph baselines share (astar, least_risk); each brings
// its own edges and heuristic.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "baselines/unreached.hpp"
#include "ghpf/baselines/grid_graph.hpp"

namespace ghpf::baselines::detail {

/// A* from start to goal. `heuristic(c)` must be admissible; `for_each_edge(c, visit)` calls
/// visit(n, cost) for each edge out of c (cost inf: no edge). Entries are ordered by (f, -g):
/// among equal f, the deeper node first (fewer re-expansions on open ground). Error(kNoPath)
/// naming `planner` if the goal is not reached.
template <class Heuristic, class Edges>
GridPath best_first(const GridGeometry& g, CellIndex start, CellIndex goal, const char* planner,
                    Heuristic&& heuristic, Edges&& for_each_edge) {
  std::vector<double> cost(g.cell_count(), kInf);
  std::vector<std::int64_t> parent(g.cell_count(), -1);
  std::vector<std::uint8_t> closed(g.cell_count(), 0);
  using Entry = std::pair<std::pair<double, double>, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t s = g.index(start);
  const std::size_t t = g.index(goal);
  cost[s] = 0.0;
  open.push({{heuristic(start), -0.0}, s});
  GridPath out;
  while (!open.empty()) {
    const std::size_t k = open.top().second;
    open.pop();
    if (closed[k]) continue;  // a stale entry: k was reached more cheaply since
    closed[k] = 1;
    ++out.expanded;
    if (k == t) break;
    for_each_edge(g.cell_of_index(k), [&](CellIndex n, double edge) {
      const std::size_t kn = g.index(n);
      if (closed[kn] || !(edge < kInf)) return;
      const double candidate = cost[k] + edge;
      if (candidate < cost[kn]) {
        cost[kn] = candidate;
        parent[kn] = static_cast<std::int64_t>(k);
        open.push({{candidate + heuristic(n), -candidate}, kn});
      }
    });
  }
  if (!closed[t]) throw_no_path(planner, start, goal);
  for (std::int64_t k = static_cast<std::int64_t>(t); k >= 0; k = parent[k]) {
    out.cells.push_back(g.cell_of_index(static_cast<std::size_t>(k)));
  }
  std::reverse(out.cells.begin(), out.cells.end());
  out.cost = cost[t];
  return out;
}

}  // namespace ghpf::baselines::detail
