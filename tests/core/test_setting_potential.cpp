// SPDX-License-Identifier: Apache-2.0
// The second-order start-free settings (neumann-inflow, dirichlet): each one's defining
// property on the discrete field, recomputed from P and V alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "setting_maps.hpp"

namespace ghpf {
namespace {

constexpr int kDi[4] = {1, -1, 0, 0};
constexpr int kDj[4] = {0, 0, 1, -1};

PotentialOptions with(HpfSetting s) {
  PotentialOptions o;
  o.setting = s;
  return o;
}

ErrorCode error_of(const FitnessMap& p, CellIndex goal, const PotentialOptions& o) {
  try {
    solve_goal_potential(p, goal, o);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

bool inside(const Potential& pot, int i, int j) {
  return i >= 0 && j >= 0 && i < pot.v.nx() && j < pot.v.ny();
}

// Boundary data held: V = 0 at the goal, V = 1 where nothing is solved, no source.
void expect_boundary_data(const Potential& pot) {
  EXPECT_EQ(pot.v[pot.goal], 0.0);
  EXPECT_EQ(pot.state[pot.goal], CellState::kSink);
  EXPECT_EQ(pot.start, (CellIndex{-1, -1}));
  for (std::size_t c = 0; c < pot.v.size(); ++c) {
    const CellState s = pot.state.storage()[c];
    EXPECT_NE(s, CellState::kSource);
    if (!is_admissible(s)) {
      EXPECT_EQ(pot.v.storage()[c], 1.0);
    }
    if (s == CellState::kActive) {
      EXPECT_GE(pot.v.storage()[c], -1e-12);
      EXPECT_LE(pot.v.storage()[c], 1.0 + 1e-9);
    }
  }
}

TEST(Dirichlet, MaximumPrincipleAndBoundaryData) {
  for (std::uint32_t seed = 0; seed <= 6; ++seed) {
    const FitnessMap p = testing::fig7_map(31, 23, seed);
    const Potential pot =
        solve_goal_potential(p, testing::fig7_goal(p), with(HpfSetting::kDirichlet));
    expect_boundary_data(pot);
    // Every active V lies within the range of its four neighbours, the wall and edge data
    // (V = 1) counted as neighbours: no interior extremum.
    double worst = 0.0;
    for (int j = 0; j < p.ny(); ++j) {
      for (int i = 0; i < p.nx(); ++i) {
        if (pot.state(i, j) != CellState::kActive) continue;
        double lo = 2.0;
        double hi = -1.0;
        for (int k = 0; k < 4; ++k) {
          const int a = i + kDi[k];
          const int b = j + kDj[k];
          const double vn = inside(pot, a, b) ? pot.v(a, b) : 1.0;
          lo = std::min(lo, vn);
          hi = std::max(hi, vn);
        }
        worst = std::max({worst, lo - pot.v(i, j), pot.v(i, j) - hi});
      }
    }
    EXPECT_LE(worst, 1e-9) << seed;
  }
}

TEST(Dirichlet, IndependentResidual) {
  const FitnessMap p = testing::fig7_map(29, 21, 3);
  PotentialOptions o = with(HpfSetting::kDirichlet);
  o.solver_params.rel_tol = 1e-12;
  const Potential pot = solve_goal_potential(p, testing::fig7_goal(p), o);
  // Flux balance of every active cell, from P: harmonic-mean faces between cells, a half cell
  // (2 P) to the wall or edge held at V = 1.
  double r2 = 0.0;
  double b2 = 0.0;
  for (int j = 0; j < p.ny(); ++j) {
    for (int i = 0; i < p.nx(); ++i) {
      if (pot.state(i, j) != CellState::kActive) continue;
      double imbalance = 0.0;
      double data = 0.0;
      for (int k = 0; k < 4; ++k) {
        const int a = i + kDi[k];
        const int b = j + kDj[k];
        if (inside(pot, a, b) && p(a, b) > 0.0) {
          imbalance += testing::hm(p(i, j), p(a, b)) * (pot.v(a, b) - pot.v(i, j));
        } else {
          imbalance += 2.0 * p(i, j) * (1.0 - pot.v(i, j));
          data += 2.0 * p(i, j);
        }
      }
      r2 += imbalance * imbalance;
      b2 += data * data;
    }
  }
  EXPECT_GT(b2, 0.0);
  EXPECT_LE(std::sqrt(r2 / b2), 1e-10);
}

TEST(Dirichlet, SymmetricMapGivesSymmetricField) {
  // The goal on the axis of a uniform 21 x 15 map: V mirrors across it (no bias of the
  // discretisation or the solver along x).
  const FitnessMap p = testing::uniform_map(21, 15);
  PotentialOptions o = with(HpfSetting::kDirichlet);
  o.solver_params.rel_tol = 1e-12;
  const Potential pot = solve_goal_potential(p, {10, 4}, o);
  for (int j = 0; j < 15; ++j)
    for (int i = 0; i < 21; ++i) EXPECT_NEAR(pot.v(i, j), pot.v(20 - i, j), 1e-9);
  // And it rises away from the goal towards the edge.
  EXPECT_LT(pot.v(10, 5), pot.v(10, 9));
  EXPECT_LT(pot.v(10, 9), pot.v(10, 14));
}

TEST(NeumannInflow, EdgeInflowBalancesTheGoal) {
  for (std::uint32_t seed = 0; seed <= 4; ++seed) {
    const FitnessMap p = testing::fig7_map(27, 19, seed);
    PotentialOptions o = with(HpfSetting::kNeumannInflow);
    o.solver_params.rel_tol = 1e-12;
    const CellIndex goal = testing::fig7_goal(p);
    const Potential pot = solve_goal_potential(p, goal, o);
    expect_boundary_data(pot);
    double top = 0.0;
    for (std::size_t c = 0; c < pot.v.size(); ++c)
      if (pot.state.storage()[c] == CellState::kActive) top = std::max(top, pot.v.storage()[c]);
    EXPECT_DOUBLE_EQ(top, 1.0);
    // Each active cell's net outflow to its neighbours is the inflow through its edge faces,
    // the same s per face for all: recover s, then check every cell and the goal against it.
    std::vector<double> imbalance;
    std::vector<int> edge_faces;
    double total_imbalance = 0.0;
    int total_faces = 0;
    double worst_interior = 0.0;
    double worst_edge_min = 0.0;
    for (int j = 0; j < p.ny(); ++j) {
      for (int i = 0; i < p.nx(); ++i) {
        if (pot.state(i, j) != CellState::kActive) continue;
        double net = 0.0;
        int faces = 0;
        double lo = 2.0;
        double hi = -1.0;
        for (int k = 0; k < 4; ++k) {
          const int a = i + kDi[k];
          const int b = j + kDj[k];
          if (!inside(pot, a, b)) {
            ++faces;
            continue;
          }
          const double g = testing::hm(p(i, j), p(a, b));
          if (g == 0.0) continue;
          net += g * (pot.v(a, b) - pot.v(i, j));
          lo = std::min(lo, pot.v(a, b));
          hi = std::max(hi, pot.v(a, b));
        }
        imbalance.push_back(net);
        edge_faces.push_back(faces);
        total_imbalance += net;
        total_faces += faces;
        // No interior extremum away from the edge; on the edge, where current enters, V may
        // be a maximum but never a minimum.
        if (faces == 0) {
          worst_interior = std::max({worst_interior, lo - pot.v(i, j), pot.v(i, j) - hi});
        } else {
          worst_edge_min = std::max(worst_edge_min, lo - pot.v(i, j));
        }
      }
    }
    ASSERT_GT(total_faces, 0);
    const double s = -total_imbalance / total_faces;
    EXPECT_GT(s, 0.0);
    for (std::size_t k = 0; k < imbalance.size(); ++k)
      EXPECT_NEAR(imbalance[k], -s * edge_faces[k], 1e-9 * s) << seed << " cell " << k;
    EXPECT_LE(worst_interior, 1e-9) << seed;
    EXPECT_LE(worst_edge_min, 1e-9) << seed;
    double into_goal = 0.0;
    for (int k = 0; k < 4; ++k) {
      const int a = goal.i + kDi[k];
      const int b = goal.j + kDj[k];
      if (inside(pot, a, b)) into_goal += testing::hm(p(goal.i, goal.j), p(a, b)) * pot.v(a, b);
    }
    EXPECT_NEAR(into_goal, s * total_faces, 1e-8 * s * total_faces) << seed;
  }
}

TEST(Settings, RefusedInputs) {
  const FitnessMap p = testing::fig7_map(20, 14);
  const CellIndex goal = testing::fig7_goal(p);
  EXPECT_EQ(error_of(p, goal, with(HpfSetting::kNeumann)), ErrorCode::kUsage);
  EXPECT_EQ(error_of(p, {20, 3}, with(HpfSetting::kDirichlet)), ErrorCode::kInvalidProblem);
  FitnessMap blocked = p;
  blocked(4, 4) = 0.0;
  EXPECT_EQ(error_of(blocked, {4, 4}, with(HpfSetting::kDirichlet)), ErrorCode::kInvalidProblem);
  // A walled map lets no current in.
  FitnessMap walled = p;
  for (int i = 0; i < 20; ++i) walled(i, 0) = walled(i, 13) = 0.0;
  for (int j = 0; j < 14; ++j) walled(0, j) = walled(19, j) = 0.0;
  EXPECT_EQ(error_of(walled, goal, with(HpfSetting::kNeumannInflow)), ErrorCode::kInvalidProblem);
  EXPECT_NO_THROW(solve_goal_potential(walled, goal, with(HpfSetting::kDirichlet)));
  // A goal sealed in its own cell.
  FitnessMap sealed = p;
  for (int k = 0; k < 4; ++k) sealed(goal.i + kDi[k], goal.j + kDj[k]) = 0.0;
  EXPECT_EQ(error_of(sealed, goal, with(HpfSetting::kDirichlet)), ErrorCode::kNoPath);
  // solve_potential is the neumann setting only.
  EXPECT_THROW(solve_potential(p, {1, 1}, goal, with(HpfSetting::kDirichlet)), Error);
}

TEST(Settings, Names) {
  for (const std::string& name : hpf_setting_names()) {
    const std::optional<HpfSetting> s = parse_hpf_setting(name);
    ASSERT_TRUE(s.has_value()) << name;
    EXPECT_EQ(hpf_setting_name(*s), name);
  }
  EXPECT_EQ(hpf_setting_names().size(), 4u);
  EXPECT_FALSE(parse_hpf_setting("Dirichlet").has_value());
  EXPECT_TRUE(needs_start(HpfSetting::kNeumann));
  EXPECT_FALSE(needs_start(HpfSetting::kBiharmonic));
}

}  // namespace
}  // namespace ghpf
