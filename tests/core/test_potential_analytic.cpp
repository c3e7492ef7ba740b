// SPDX-License-Identifier: Apache-2.0
// The discrete field against closed-form solutions of eq. (10).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ghpf/potential/potential.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

// A strip of piecewise-constant P: the current I is the same through every cross-section, so
// the exact solution is piecewise linear with slope -I/P in each cell. Between cell centres k and
// k+1 it falls by I h (1/(2 P_k) + 1/(2 P_k+1)), which the harmonic-mean face reproduces exactly.
TEST(Analytic, PiecewiseConstantStripIsPiecewiseLinear) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    const int n = 30 + 17 * trial;
    FitnessMap p = testing::uniform_map(n, 1, 1.0, 0.25);
    // Three bands of different P, as in a layered medium.
    const double band[3] = {u(rng), u(rng), u(rng)};
    for (int i = 0; i < n; ++i) p(i, 0) = band[(3 * i) / n];
    for (const std::string solver : {"mg", "cg"}) {
      PotentialOptions o;
      o.solver = solver;
      const Potential pot = solve_potential(p, {0, 0}, {n - 1, 0}, o);
      // Continuous solution: V(x) = 1 - I * integral_{x_0}^{x} ds / P, I = 1 / total.
      std::vector<double> drop(n, 0.0);
      for (int i = 1; i < n; ++i) drop[i] = drop[i - 1] + 0.5 / p(i - 1, 0) + 0.5 / p(i, 0);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(pot.v(i, 0), 1.0 - drop[i] / drop[n - 1], 1e-9) << solver << " cell " << i;
      }
    }
  }
}

// A point source and a point sink in a large uniform domain: away from both and from the edge,
// V follows the free-space field V = 1/2 + k ln(|x - x_T| / |x - x_S|).
TEST(Analytic, UniformPointSourceMatchesLogR) {
  const int n = 385;  // edge 180 cells away: its images perturb the ring by (24/385)^2 ~ 0.4%
  const FitnessMap p = testing::uniform_map(n, n);
  const CellIndex s{192 - 12, 192};
  const CellIndex t{192 + 12, 192};
  const Potential pot = solve_potential(p, s, t);
  // Fit k by least squares on a ring of points 5..10 cells from the source, then check.
  double num = 0.0, den = 0.0;
  std::vector<std::pair<double, double>> samples;  // (ln ratio, V - 1/2)
  for (int j = 192 - 14; j <= 192 + 14; ++j) {
    for (int i = s.i - 14; i <= s.i + 14; ++i) {
      const double rs = std::hypot(i - s.i, j - s.j);
      if (rs < 5.0 || rs > 10.0) continue;
      const double rt = std::hypot(i - t.i, j - t.j);
      const double x = std::log(rt / rs);
      samples.push_back({x, pot.v(i, j) - 0.5});
      num += x * (pot.v(i, j) - 0.5);
      den += x * x;
    }
  }
  const double k = num / den;
  EXPECT_GT(k, 0.0);
  double worst = 0.0;
  for (const auto& [x, y] : samples) worst = std::max(worst, std::abs(y - k * x));
  // The lattice Green's function differs from ln r by O(1/r^2) terms; a wrong face weight or an
  // anisotropic stencil misses by 10% or more.
  EXPECT_LT(worst, 0.02 * k) << "k = " << k;
  // Antisymmetry: V(mirror) = 1 - V.
  EXPECT_NEAR(pot.v(192 - 40, 192) + pot.v(192 + 40, 192), 1.0, 1e-8);
}

}  // namespace
}  // namespace ghpf
