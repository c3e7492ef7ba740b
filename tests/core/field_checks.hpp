// SPDX-License-Identifier: Apache-2.0
// Checks of a solved field computed from P directly, independent of the solver's own operator.
#pragma once

#include <algorithm>
#include <cmath>

#include "ghpf/potential/potential.hpp"

namespace ghpf::testing {

inline double hm(double a, double b) {
  return (a > 0 && b > 0) ? 2 * a * b / (a + b) : 0.0;
}

/// ||flux imbalance over active cells|| / ||current injected next to the source||: the relative
/// residual of eq. (10), recomputed from P and V alone.
inline double independent_relative_residual(const FitnessMap& p, const Potential& pot) {
  const GridGeometry& g = p.geometry();
  double r2 = 0.0;
  double b2 = 0.0;
  const int di[4] = {1, -1, 0, 0};
  const int dj[4] = {0, 0, 1, -1};
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (pot.state(i, j) != CellState::kActive) continue;
      double imbalance = 0.0;
      double injected = 0.0;
      for (int k = 0; k < 4; ++k) {
        const int a = i + di[k];
        const int b = j + dj[k];
        if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;  // zero flux through the edge
        const double cond = hm(p(i, j), p(a, b));
        imbalance += cond * (pot.v(a, b) - pot.v(i, j));
        if (pot.state(a, b) == CellState::kSource) injected += cond;
      }
      r2 += imbalance * imbalance;
      b2 += injected * injected;
    }
  }
  return std::sqrt(r2) / std::sqrt(b2);
}

/// Largest violation of the discrete maximum principle: how far an active cell's V lies outside
/// [min, max] of its admissible 4-neighbours (0 when the principle holds).
inline double max_principle_violation(const Potential& pot) {
  const GridGeometry& g = pot.v.geometry();
  double worst = 0.0;
  const int di[4] = {1, -1, 0, 0};
  const int dj[4] = {0, 0, 1, -1};
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (pot.state(i, j) != CellState::kActive) continue;
      double lo = 2.0;
      double hi = -1.0;
      for (int k = 0; k < 4; ++k) {
        const int a = i + di[k];
        const int b = j + dj[k];
        if (a < 0 || b < 0 || a >= g.nx || b >= g.ny || !is_admissible(pot.state(a, b))) continue;
        lo = std::min(lo, pot.v(a, b));
        hi = std::max(hi, pot.v(a, b));
      }
      worst = std::max({worst, lo - pot.v(i, j), pot.v(i, j) - hi});
    }
  }
  return worst;
}

}  // namespace ghpf::testing
