// SPDX-License-Identifier: Apache-2.0
// An independent reference for the grid baselines: Bellman-Ford relaxation to a fixed point on
// the 8-connected graph, written without any of the library's graph code.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::testing {

/// Least cost from every cell to `goal` (infinity where unreachable): edge = length x mean 1/P,
/// diagonals only where both side cells have P > 0.
inline std::vector<double> brute_force_costs(const FitnessMap& p, CellIndex goal) {
  const GridGeometry& g = p.geometry();
  const auto open = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < g.nx && j < g.ny && p(i, j) > 0.0;
  };
  std::vector<double> d(g.cell_count(), std::numeric_limits<double>::infinity());
  d[g.index(goal)] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        if (!open(i, j)) continue;
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            if ((di == 0 && dj == 0) || !open(i + di, j + dj)) continue;
            if (di != 0 && dj != 0 && !(open(i + di, j) && open(i, j + dj))) continue;
            const double len = (di != 0 && dj != 0) ? std::numbers::sqrt2 : 1.0;
            const double e = g.resolution * len * 0.5 * (1.0 / p(i, j) + 1.0 / p(i + di, j + dj));
            const double via = d[g.index(i + di, j + dj)] + e;
            if (via < d[g.index(i, j)] * (1.0 - 1e-15)) {
              d[g.index(i, j)] = via;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d;
}

}  // namespace ghpf::testing
