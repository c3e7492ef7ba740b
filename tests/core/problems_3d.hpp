// SPDX-License-Identifier: Apache-2.0
// A 3D GHPF problem assembled by hand (7-point harmonic-mean faces, V = 1 / 0 at two cells,
// zero flux at the edge) for the solver tests, and its residual recomputed from P and V alone.
#pragma once

#include <cmath>
#include <cstdint>
#include <queue>
#include <random>
#include <vector>

#include "field_checks.hpp"
#include "ghpf/solver/stencil.hpp"

namespace ghpf::testing {

struct Problem3d {
  int nx = 0, ny = 0, nz = 0;
  std::vector<double> p;
  std::vector<double> fixed_value;  // NaN where the cell is not a Dirichlet cell
  StencilSystem system;
  std::vector<double> rhs;

  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * ny + static_cast<std::size_t>(j)) * nx +
           static_cast<std::size_t>(i);
  }
};

/// Calls f(neighbour index, conductance) for the up to six face neighbours of (i, j, k).
template <class F>
void for_each_neighbour(const Problem3d& q, int i, int j, int k, F&& f) {
  const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& s : d) {
    const int a = i + s[0], b = j + s[1], c = k + s[2];
    if (a < 0 || b < 0 || c < 0 || a >= q.nx || b >= q.ny || c >= q.nz) continue;
    f(q.index(a, b, c), hm(q.p[q.index(i, j, k)], q.p[q.index(a, b, c)]));
  }
}

/// Assembles the system of P with V = 1 at `source` and 0 at `sink`: the unknowns are the cells
/// joined to the source through faces of positive conductance (the rest is left out).
inline void assemble(Problem3d& q, std::size_t source, std::size_t sink) {
  const std::size_t n = q.p.size();
  q.fixed_value.assign(n, NAN);
  q.fixed_value[source] = 1.0;
  q.fixed_value[sink] = 0.0;
  StencilSystem& a = q.system;
  a = StencilSystem{};
  a.nx = q.nx;
  a.ny = q.ny;
  a.nz = q.nz;
  a.east.assign(n, 0.0);
  a.north.assign(n, 0.0);
  a.up.assign(n, 0.0);
  a.diag_extra.assign(n, 0.0);
  a.unknown.assign(n, 0);
  q.rhs.assign(n, 0.0);
  std::vector<std::uint8_t> seen(n, 0);
  std::queue<std::size_t> todo;
  todo.push(source);
  seen[source] = 1;
  while (!todo.empty()) {
    const std::size_t c = todo.front();
    todo.pop();
    const int i = static_cast<int>(c % q.nx), j = static_cast<int>(c / q.nx % q.ny),
              k = static_cast<int>(c / (static_cast<std::size_t>(q.nx) * q.ny));
    for_each_neighbour(q, i, j, k, [&](std::size_t d, double g) {
      if (g > 0.0 && !seen[d]) {
        seen[d] = 1;
        todo.push(d);
      }
    });
  }
  for (std::size_t c = 0; c < n; ++c) a.unknown[c] = seen[c] && std::isnan(q.fixed_value[c]);
  const std::size_t sx = 1, sy = static_cast<std::size_t>(q.nx), sz = sy * q.ny;
  for (int k = 0; k < q.nz; ++k) {
    for (int j = 0; j < q.ny; ++j) {
      for (int i = 0; i < q.nx; ++i) {
        const std::size_t c = q.index(i, j, k);
        auto couple = [&](std::size_t d, std::vector<double>& slot) {
          const double g = hm(q.p[c], q.p[d]);
          if (g == 0.0) return;
          if (a.unknown[c] && a.unknown[d]) {
            slot[c] = g;
          } else if (a.unknown[c] && !std::isnan(q.fixed_value[d])) {
            a.diag_extra[c] += g;
            q.rhs[c] += g * q.fixed_value[d];
          } else if (a.unknown[d] && !std::isnan(q.fixed_value[c])) {
            a.diag_extra[d] += g;
            q.rhs[d] += g * q.fixed_value[c];
          }
        };
        if (i + 1 < q.nx) couple(c + sx, a.east);
        if (j + 1 < q.ny) couple(c + sy, a.north);
        if (k + 1 < q.nz) couple(c + sz, a.up);
      }
    }
  }
}

/// An n^3 problem: P = `blocked` with probability `fraction`, else lo + (1 - lo) U; source and
/// sink near opposite corners (set to P = 1).
inline Problem3d random_problem_3d(int n, std::uint32_t seed, double fraction, double blocked = 0.0,
                                   double lo = 0.05) {
  Problem3d q;
  q.nx = q.ny = q.nz = n;
  q.p.resize(static_cast<std::size_t>(n) * n * n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : q.p) v = u(rng) < fraction ? blocked : lo + (1.0 - lo) * u(rng);
  const std::size_t source = q.index(1, 1, 1), sink = q.index(n - 2, n - 2, n - 2);
  q.p[source] = q.p[sink] = 1.0;
  assemble(q, source, sink);
  return q;
}

/// The field with the Dirichlet values in place and x on the unknowns (other cells: `rest`).
inline std::vector<double> full_field(const Problem3d& q, const std::vector<double>& x,
                                      double rest = 0.0) {
  std::vector<double> v(q.p.size(), rest);
  for (std::size_t c = 0; c < v.size(); ++c) {
    if (!std::isnan(q.fixed_value[c])) v[c] = q.fixed_value[c];
    if (q.system.unknown[c]) v[c] = x[c];
  }
  return v;
}

/// ||flux imbalance over the unknowns|| / ||current injected next to the Dirichlet cells||,
/// from P and the field alone (not from the assembled system).
inline double independent_relative_residual_3d(const Problem3d& q, const std::vector<double>& x) {
  const std::vector<double> v = full_field(q, x);
  double r2 = 0.0, b2 = 0.0;
  for (int k = 0; k < q.nz; ++k) {
    for (int j = 0; j < q.ny; ++j) {
      for (int i = 0; i < q.nx; ++i) {
        const std::size_t c = q.index(i, j, k);
        if (!q.system.unknown[c]) continue;
        double imbalance = 0.0, injected = 0.0;
        for_each_neighbour(q, i, j, k, [&](std::size_t d, double g) {
          imbalance += g * (v[d] - v[c]);
          if (!std::isnan(q.fixed_value[d])) injected += g * q.fixed_value[d];
        });
        r2 += imbalance * imbalance;
        b2 += injected * injected;
      }
    }
  }
  return std::sqrt(r2) / std::sqrt(b2);
}

/// Largest amount by which an unknown lies outside [min, max] of its coupled neighbours.
inline double max_principle_violation_3d(const Problem3d& q, const std::vector<double>& x) {
  const std::vector<double> v = full_field(q, x);
  double worst = 0.0;
  for (int k = 0; k < q.nz; ++k) {
    for (int j = 0; j < q.ny; ++j) {
      for (int i = 0; i < q.nx; ++i) {
        const std::size_t c = q.index(i, j, k);
        if (!q.system.unknown[c]) continue;
        double lo = 2.0, hi = -1.0;
        for_each_neighbour(q, i, j, k, [&](std::size_t d, double g) {
          if (g <= 0.0) return;
          lo = std::min(lo, v[d]);
          hi = std::max(hi, v[d]);
        });
        worst = std::max({worst, lo - v[c], v[c] - hi});
      }
    }
  }
  return worst;
}

}  // namespace ghpf::testing
