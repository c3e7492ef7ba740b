// SPDX-License-Identifier: Apache-2.0
#include "ghpf/baselines/astar.hpp"

#include "baselines/best_first.hpp"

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

  return detail::best_first(g, start, goal, "A*", h, [&](CellIndex c, auto&& visit) {
    for (const Move& m : moves()) {
      if (!move_allowed(p, c, m)) continue;
      const CellIndex n{c.i + m.di, c.j + m.dj};
      visit(n, edge_cost(p, c, n, m.length));
    }
  });
}

}  // namespace ghpf::baselines
