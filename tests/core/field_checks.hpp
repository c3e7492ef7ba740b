// SPDX-License-Identifier: Apache-2.0
// Checks of a solved field computed from P directly, independent of the solver's own operator,
// on maps (5-point) and volumes (7-point) alike.
#pragma once

#include <algorithm>
#include <cmath>

#include "ghpf/potential/potential.hpp"

namespace ghpf::testing {

inline double hm(double a, double b) {
  return (a > 0 && b > 0) ? 2 * a * b / (a + b) : 0.0;
}

/// Calls f(neighbour) for the face neighbours of c inside g (+x, -x, +y, -y (, +z, -z)): the
/// edge of the grid carries no flux.
template <int D, class F>
void for_each_face_neighbour(const Geometry<D>& g, const Index<D>& c, F&& f) {
  for (int axis = 0; axis < D; ++axis) {
    for (const int step : {1, -1}) {
      Index<D> n = c;
      n[axis] += step;
      if (g.contains(n)) f(n);
    }
  }
}

/// ||flux imbalance over active cells|| / ||current injected next to the source||: the relative
/// residual of eq. (10), recomputed from P and V alone.
template <int D>
double independent_relative_residual(const Fitness<D>& p, const BasicPotential<D>& pot) {
  const Geometry<D>& g = p.geometry();
  double r2 = 0.0;
  double b2 = 0.0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    if (pot.state.storage()[n] != CellState::kActive) continue;
    const Index<D> c = g.cell_of_index(n);
    double imbalance = 0.0;
    double injected = 0.0;
    for_each_face_neighbour(g, c, [&](const Index<D>& m) {
      const double cond = hm(p[c], p[m]);
      imbalance += cond * (pot.v[m] - pot.v[c]);
      if (pot.state[m] == CellState::kSource) injected += cond;
    });
    r2 += imbalance * imbalance;
    b2 += injected * injected;
  }
  return std::sqrt(r2) / std::sqrt(b2);
}

/// Largest violation of the discrete maximum principle: how far an active cell's V lies outside
/// [min, max] of its admissible face neighbours (0 when the principle holds).
template <int D>
double max_principle_violation(const BasicPotential<D>& pot) {
  const Geometry<D>& g = pot.v.geometry();
  double worst = 0.0;
  for (std::size_t n = 0; n < pot.v.size(); ++n) {
    if (pot.state.storage()[n] != CellState::kActive) continue;
    const Index<D> c = g.cell_of_index(n);
    double lo = 2.0;
    double hi = -1.0;
    for_each_face_neighbour(g, c, [&](const Index<D>& m) {
      if (!is_admissible(pot.state[m])) return;
      lo = std::min(lo, pot.v[m]);
      hi = std::max(hi, pot.v[m]);
    });
    worst = std::max({worst, lo - pot.v[c], pot.v[c] - hi});
  }
  return worst;
}

}  // namespace ghpf::testing
