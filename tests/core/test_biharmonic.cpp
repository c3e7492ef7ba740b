// SPDX-License-Identifier: Apache-2.0
// The biharmonic setting: the 13-point residual recomputed as two 5-point Laplacians, the
// boundary data, and agreement with an independent dense solve of the clamped-plate energy.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "setting_maps.hpp"

namespace ghpf {
namespace {

PotentialOptions biharmonic(double tol = 1e-11) {
  PotentialOptions o;
  o.setting = HpfSetting::kBiharmonic;
  o.solver_params.rel_tol = tol;
  return o;
}

// V on a grid padded by two cells, 1 beyond the map edge (the clamped band).
struct Padded {
  int nx, ny;
  std::vector<double> v;
  double& at(int i, int j) { return v[static_cast<std::size_t>((j + 2) * (nx + 4) + i + 2)]; }
};

Padded pad(const Field<double>& f) {
  Padded p{f.nx(), f.ny(),
           std::vector<double>(static_cast<std::size_t>((f.nx() + 4) * (f.ny() + 4)), 1.0)};
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i) p.at(i, j) = f(i, j);
  return p;
}

// del^4 at the active cells as L(L V), L the 5-point negative Laplacian on the padded grid.
std::vector<double> laplacian_squared(const Potential& pot, const Field<double>& v) {
  Padded x = pad(v);
  Padded lx = x;
  for (int j = -1; j <= v.ny(); ++j)
    for (int i = -1; i <= v.nx(); ++i)
      lx.at(i, j) =
          4 * x.at(i, j) - x.at(i + 1, j) - x.at(i - 1, j) - x.at(i, j + 1) - x.at(i, j - 1);
  std::vector<double> out;
  for (int j = 0; j < v.ny(); ++j)
    for (int i = 0; i < v.nx(); ++i)
      if (pot.state(i, j) == CellState::kActive)
        out.push_back(4 * lx.at(i, j) - lx.at(i + 1, j) - lx.at(i - 1, j) - lx.at(i, j + 1) -
                      lx.at(i, j - 1));
  return out;
}

double norm(const std::vector<double>& a) {
  double s = 0.0;
  for (double x : a) s += x * x;
  return std::sqrt(s);
}

TEST(Biharmonic, ResidualOfTheThirteenPointOperator) {
  for (std::uint32_t seed = 0; seed <= 3; ++seed) {
    const FitnessMap p = testing::fig7_map(33, 25, seed);
    const Potential pot = solve_goal_potential(p, testing::fig7_goal(p), biharmonic());
    EXPECT_TRUE(pot.report.converged);
    // ||del^4 V|| over the unknowns, relative to del^4 of the data alone (unknowns at 0),
    // which is the norm of the right-hand side.
    Field<double> data = pot.v;
    for (std::size_t c = 0; c < data.size(); ++c)
      if (pot.state.storage()[c] == CellState::kActive) data.storage()[c] = 0.0;
    const double rel = norm(laplacian_squared(pot, pot.v)) / norm(laplacian_squared(pot, data));
    EXPECT_LE(rel, 1e-10) << seed;
    // The boundary data: V = 0 at the goal, 1 where nothing is solved.
    EXPECT_EQ(pot.v[pot.goal], 0.0);
    for (std::size_t c = 0; c < pot.v.size(); ++c)
      if (!is_admissible(pot.state.storage()[c])) {
        EXPECT_EQ(pot.v.storage()[c], 1.0);
      }
  }
}

// Dense Gaussian elimination with partial pivoting.
std::vector<double> dense_solve(std::vector<std::vector<double>> a, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = k;
    for (std::size_t r = k + 1; r < n; ++r)
      if (std::abs(a[r][k]) > std::abs(a[piv][k])) piv = r;
    std::swap(a[k], a[piv]);
    std::swap(b[k], b[piv]);
    for (std::size_t r = k + 1; r < n; ++r) {
      const double f = a[r][k] / a[k][k];
      for (std::size_t c = k; c < n; ++c) a[r][c] -= f * a[k][c];
      b[r] -= f * b[k];
    }
  }
  std::vector<double> x(n);
  for (std::size_t k = n; k-- > 0;) {
    double s = b[k];
    for (std::size_t c = k + 1; c < n; ++c) s -= a[k][c] * x[c];
    x[k] = s / a[k][k];
  }
  return x;
}

TEST(Biharmonic, AgreesWithADenseSolveOfTheClampedPlateEnergy) {
  // Tiny map with an obstacle. Independently: minimise sum over all padded rows r of
  // (L V)_r^2 (the discrete integral of (del^2 V)^2) over the unknowns, V = 1 on the band and
  // the obstacle, V = 0 at the goal: the normal equations L_U^T L_U x = -L_U^T L_F V_F, by
  // explicit matrices.
  FitnessMap p = testing::uniform_map(7, 6);
  p(3, 2) = p(3, 3) = 0.0;
  const CellIndex goal{5, 3};
  const Potential pot = solve_goal_potential(p, goal, biharmonic(1e-13));
  const int px = 7 + 4;
  const int py = 6 + 4;
  auto cell = [&](int i, int j) { return (j + 2) * px + (i + 2); };  // padded index of (i, j)
  std::vector<int> unknown_of(px * py, -1);
  std::vector<double> fixed(px * py, 1.0);
  int n = 0;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 7; ++i) {
      if (p(i, j) > 0.0 && !(CellIndex{i, j} == goal)) unknown_of[cell(i, j)] = n++;
      if (CellIndex{i, j} == goal) fixed[cell(i, j)] = 0.0;
    }
  std::vector<std::vector<double>> m(n, std::vector<double>(n, 0.0));
  std::vector<double> rhs(n, 0.0);
  for (int rj = 1; rj < py - 1; ++rj) {
    for (int ri = 1; ri < px - 1; ++ri) {
      // Row r of L: 4 at r, -1 at its four neighbours.
      std::vector<std::pair<int, double>> row = {{rj * px + ri, 4.0},
                                                 {rj * px + ri + 1, -1.0},
                                                 {rj * px + ri - 1, -1.0},
                                                 {(rj + 1) * px + ri, -1.0},
                                                 {(rj - 1) * px + ri, -1.0}};
      double data = 0.0;
      for (const auto& [c, w] : row)
        if (unknown_of[c] < 0) data += w * fixed[c];
      for (const auto& [c1, w1] : row) {
        if (unknown_of[c1] < 0) continue;
        rhs[unknown_of[c1]] -= w1 * data;
        for (const auto& [c2, w2] : row)
          if (unknown_of[c2] >= 0) m[unknown_of[c1]][unknown_of[c2]] += w1 * w2;
      }
    }
  }
  const std::vector<double> x = dense_solve(m, rhs);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 7; ++i)
      if (unknown_of[cell(i, j)] >= 0) {
        EXPECT_NEAR(pot.v(i, j), x[unknown_of[cell(i, j)]], 1e-9);
      }
}

TEST(Biharmonic, RefusesWhatItCannotDo) {
  PotentialOptions cg = biharmonic();
  cg.solver = "cg";
  const FitnessMap small = testing::fig7_map(20, 14);
  try {
    solve_goal_potential(small, testing::fig7_goal(small), cg);
    ADD_FAILURE() << "cg accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
  const FitnessMap big = testing::uniform_map(513, 512);
  try {
    solve_goal_potential(big, {10, 10}, biharmonic());
    ADD_FAILURE() << "513 x 512 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kTooLarge);
    EXPECT_NE(std::string(e.what()).find("biharmonic"), std::string::npos);
  }
}

}  // namespace
}  // namespace ghpf
