// SPDX-License-Identifier: Apache-2.0
// One test body run against every solver behind make_solver (AMGCL's test_solver pattern), on
// maps (5-point systems) and volumes (7-point, nz > 1) alike: each body is written once over the
// dimension D, and the per-dimension problems come from Problems<D>.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <ostream>
#include <random>
#include <stop_token>
#include <string>
#include <type_traits>
#include <vector>

#include "field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"
#include "problems.hpp"
#include "solvers_under_test.hpp"

namespace ghpf {
namespace {

using testing::Case;

/// An n^D problem: P = `blocked` with probability `fraction`, else lo + (1 - lo) U; start and
/// goal near opposite corners (set to P = 1).
template <int D>
Case<D> random_cube(const char* name, int n, std::uint32_t seed, double fraction,
                    double blocked = 0.0, double lo = 0.05) {
  Case<D> c{
      name, testing::obstacle_grid(testing::cube<D>(n), seed, fraction, blocked, true, lo), {}, {}};
  c.start = testing::corner<D>(1);
  c.goal = testing::corner<D>(n - 2);
  c.p[c.start] = c.p[c.goal] = 1.0;
  return c;
}

/// The problems each body runs on, per dimension.
template <int D>
struct Problems;

template <>
struct Problems<2> {
  static std::vector<Case<2>> cases() {
    std::vector<Case<2>> out;
    out.push_back({"uniform", testing::uniform_map(40, 30), {2, 3}, {35, 25}});
    out.push_back({"white_noise", testing::white_noise_map(48, 48, 7), {1, 1}, {46, 40}});
    FitnessMap obstacles = testing::obstacle_map(50, 40, 11, 0.25);
    obstacles(1, 1) = 1.0;
    obstacles(48, 38) = 1.0;
    out.push_back({"obstacles_zero", obstacles, {1, 1}, {48, 38}});
    FitnessMap contrast = testing::obstacle_map(40, 40, 5, 0.3, 1e-4, false);
    contrast(0, 0) = 1.0;
    contrast(39, 39) = 1.0;
    out.push_back({"obstacles_1e-4", contrast, {0, 0}, {39, 39}});
    return out;
  }
  /// A problem and the cells blocked to make a nearby one (the warm-start test).
  static Case<2> warm_start() { return cases()[1]; }
  static std::vector<CellIndex> warm_start_blocked() { return {{20, 20}, {21, 20}}; }
  static Case<2> cancel() { return cases()[1]; }
  static Case<2> not_converged() { return cases()[1]; }
  static Case<2> operator_case() {
    FitnessMap q = testing::obstacle_map(30, 20, 3, 0.2);
    q(0, 0) = 1.0;
    q(29, 19) = 1.0;
    return {"operator", q, {0, 0}, {29, 19}};
  }
  static Case<2> flux_case() { return operator_case(); }
};

template <>
struct Problems<3> {
  static std::vector<Case<3>> cases() {
    std::vector<Case<3>> out;
    out.push_back(random_cube<3>("uniform", 14, 1, 0.0, 0.0, 1.0));
    out.push_back(random_cube<3>("white_noise", 16, 2, 0.0, 0.0, 0.01));
    out.push_back(random_cube<3>("obstacles_zero", 18, 3, 0.3));
    out.push_back(random_cube<3>("obstacles_1e-6", 16, 4, 0.3, 1e-6, 1.0));
    // A thin slab (nz = 2) with obstacles: the smallest 3D case, coarsened mostly in-plane.
    FitnessVolume flat =
        testing::obstacle_grid(VolumeGeometry{24, 20, 2, 1.0, {}}, 6, 0.25, 0.0, true, 0.1);
    flat(0, 0, 0) = flat(23, 19, 1) = 1.0;
    out.push_back({"slab_obstacles", flat, {0, 0, 0}, {23, 19, 1}});
    return out;
  }
  static Case<3> warm_start() { return random_cube<3>("warm_start", 16, 7, 0.2); }
  static std::vector<VoxelIndex> warm_start_blocked() { return {{8, 8, 8}, {9, 8, 8}}; }
  static Case<3> cancel() { return random_cube<3>("cancel", 16, 8, 0.2); }
  static Case<3> not_converged() { return cases()[1]; }
  static Case<3> operator_case() { return random_cube<3>("operator", 10, 10, 0.2); }
  static Case<3> flux_case() { return random_cube<3>("flux", 9, 11, 0.25); }
};

/// The cell roles of c (classify_cells) and the system solve_potential assembles from them,
/// with P itself as the conductivity.
template <int D>
struct Assembled {
  BasicPotential<D> roles;
  AssembledSystem s;
};
template <int D>
Assembled<D> assemble(const Fitness<D>& p, Index<D> start, Index<D> goal) {
  Assembled<D> a;
  classify_cells(p, start, goal, a.roles);
  a.s = assemble_system(face_conductances(p), a.roles.state);
  return a;
}

using testing::in_dimension;

class EverySolver : public testing::SolverTest {};

TEST_P(EverySolver, IndependentResidualMeetsTolerance) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    for (const Case<D>& c : Problems<D>::cases()) {
      const BasicPotential<D> pot = solve_potential(c.p, c.start, c.goal, options());
      EXPECT_TRUE(pot.report.converged) << c.name;
      EXPECT_LE(pot.report.relative_residual, 1e-10) << c.name;
      // Recomputed from P and V alone; a little slack for the different summation order.
      EXPECT_LE(testing::independent_relative_residual(c.p, pot), 2e-10) << c.name;
    }
  });
}

TEST_P(EverySolver, DiscreteMaximumPrincipleAndTheSinkIsReached) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    for (const Case<D>& c : Problems<D>::cases()) {
      const BasicPotential<D> pot = solve_potential(c.p, c.start, c.goal, options());
      EXPECT_LE(testing::max_principle_violation(pot), 1e-9) << c.name;
      double lo = 1.0;
      for (std::size_t k = 0; k < pot.v.size(); ++k) {
        const double v = pot.v.storage()[k];
        EXPECT_TRUE(v >= -1e-9 && v <= 1.0 + 1e-9) << c.name;
        if (pot.state.storage()[k] == CellState::kActive) lo = std::min(lo, v);
      }
      EXPECT_LT(lo, 0.5) << c.name << ": the sink is not connected, the field is flat";
    }
  });
}

TEST_P(EverySolver, WarmStartLowersIterations) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    const Case<D> c = Problems<D>::warm_start();
    const BasicPotential<D> cold = solve_potential(c.p, c.start, c.goal, options());
    // A nearby problem: the same P with a few cells blocked, warm-started from the old field.
    Fitness<D> changed = c.p;
    for (const Index<D>& b : Problems<D>::warm_start_blocked()) changed[b] = 0.0;
    const BasicPotential<D> fresh = solve_potential(changed, c.start, c.goal, options());
    const BasicPotential<D> warm =
        solve_potential(changed, c.start, c.goal, options(), {}, &cold.v);
    EXPECT_LT(warm.report.iterations, fresh.report.iterations);
    EXPECT_LT(warm.report.initial_residual, fresh.report.initial_residual);
    EXPECT_LE(testing::independent_relative_residual(changed, warm), 2e-10);
  });
}

TEST_P(EverySolver, CancellationStopsTheSolve) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    const Case<D> c = Problems<D>::cancel();
    std::stop_source stop;
    SolveControl control;
    control.stop = stop.get_token();
    int calls = 0;
    control.progress = [&](int, double) {
      if (++calls == 2) stop.request_stop();
    };
    try {
      solve_potential(c.p, c.start, c.goal, options(), control);
      FAIL() << "not cancelled";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kCancelled);
    }
    EXPECT_EQ(calls, 2);
  });
}

TEST_P(EverySolver, DisconnectedRegionsAreLeftOutWithoutNaN) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    // 20 x 10 (x 10): a wall at i = 10 splits the grid; a sealed pocket (one cell inside, the
    // box [3, 5] x [2, 4] (x [2, 4]) with P = 0 on its border) on the start's side.
    Geometry<D> g{};
    g.nx = 20;
    g.ny = 10;
    if constexpr (D == 3) g.nz = 10;
    Fitness<D> p(g, 1.0);
    for (std::size_t n = 0; n < p.size(); ++n) {
      const Index<D> c = g.cell_of_index(n);
      if (c.i == 10) p[c] = 0.0;
      bool inside = c.i >= 3 && c.i <= 5, border = c.i == 3 || c.i == 5;
      for (int axis = 1; axis < D; ++axis) {
        inside = inside && c[axis] >= 2 && c[axis] <= 4;
        border = border || c[axis] == 2 || c[axis] == 4;
      }
      if (inside) p[c] = border ? 0.0 : 0.7;
    }
    const BasicPotential<D> pot =
        solve_potential(p, testing::corner<D>(1), testing::corner<D>(8), options());
    // The far side of the wall and the pocket.
    const std::size_t far = D == 2 ? 9u * 10u : 9u * 10u * 10u;
    EXPECT_EQ(pot.excluded_cells, far + 1u);
    for (double v : pot.v.storage()) EXPECT_TRUE(std::isfinite(v));
    Index<D> beyond = testing::corner<D>(5), pocket = testing::corner<D>(3);
    beyond.i = 15;
    pocket.i = 4;
    EXPECT_EQ(pot.state[beyond], CellState::kExcluded);
    EXPECT_EQ(pot.state[pocket], CellState::kExcluded);
    EXPECT_EQ(pot.v[beyond], 1.0);
  });
}

TEST_P(EverySolver, CellsLeftOutAreUntouchedAndFinite) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    // The solver on its own: cells that are not unknowns keep the initial guess.
    Case<D> q = random_cube<D>("split", 12, 9, 0.0, 0.0, 0.5);
    const Geometry<D>& g = q.p.geometry();
    for (std::size_t n = 0; n < q.p.size(); ++n) {
      if (g.cell_of_index(n).i == 6) q.p.storage()[n] = 0.0;  // a wall splits the box
    }
    Index<D> sink = testing::corner<D>(10);
    sink.i = 4;
    Assembled<D> a = assemble(q.p, q.start, sink);
    std::vector<double> x(q.p.size(), 0.25);
    const SolveReport r = make_solver(GetParam().solver)->solve(a.s.system, a.s.rhs, x, {}, {});
    EXPECT_TRUE(r.converged);
    for (std::size_t c = 0; c < x.size(); ++c) {
      EXPECT_TRUE(std::isfinite(x[c]));
      if (!a.s.system.unknown[c]) {
        EXPECT_EQ(x[c], 0.25);
      }
    }
    Index<D> far = testing::corner<D>(5);
    far.i = 9;
    EXPECT_EQ(a.s.system.unknown[g.index(far)], 0);  // the far side is not part of the system
    // The field: x on the unknowns, the Dirichlet values at the source and the sink.
    BasicPotential<D>& pot = a.roles;
    pot.v = Field<double, D>(g, 1.0);
    for (std::size_t c = 0; c < x.size(); ++c) {
      if (a.s.system.unknown[c]) pot.v.storage()[c] = x[c];
    }
    pot.v[sink] = 0.0;
    EXPECT_LE(testing::independent_relative_residual(q.p, pot), 2e-10);
  });
}

TEST_P(EverySolver, MaxIterationsReportsNotConverged) {
  in_dimension(dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    PotentialOptions o = options();
    o.solver_params.max_iterations = 1;
    const Case<D> c = Problems<D>::not_converged();
    try {
      solve_potential(c.p, c.start, c.goal, o);
      FAIL() << "converged in one iteration?";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNotConverged);
    }
  });
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver, ::testing::ValuesIn(testing::solver_cases()),
                         testing::solver_case_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EverySolver);

#ifndef GHPF_TEST_HYPRE_SOLVERS  // solver-independent: once, in core_tests

template <class T>
class Operator : public ::testing::Test {};
using testing::BothDimensions;
TYPED_TEST_SUITE(Operator, BothDimensions);

TYPED_TEST(Operator, SymmetricAndPositiveDefinite) {
  constexpr int D = TypeParam::value;
  const Case<D> c = Problems<D>::operator_case();
  const AssembledSystem s = assemble(c.p, c.start, c.goal).s;
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::size_t size = s.system.size();
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(size), y(size), ax(size), ay(size);
    for (std::size_t k = 0; k < size; ++k) {
      x[k] = s.system.unknown[k] ? n(rng) : 0.0;
      y[k] = s.system.unknown[k] ? n(rng) : 0.0;
    }
    apply(s.system, x, ax);
    apply(s.system, y, ay);
    double xay = 0, yax = 0, xax = 0;
    for (std::size_t k = 0; k < size; ++k) {
      xay += x[k] * ay[k];
      yax += y[k] * ax[k];
      xax += x[k] * ax[k];
    }
    EXPECT_NEAR(xay, yax, 1e-10 * std::abs(xay) + 1e-12);
    EXPECT_GT(xax, 0.0);
  }
}

TYPED_TEST(Operator, ApplyMatchesTheFluxBalance) {
  // A x recomputed from P: the 5- / 7-point flux balance, including the Dirichlet neighbours'
  // share (moved to the diagonal).
  constexpr int D = TypeParam::value;
  const Case<D> c = Problems<D>::flux_case();
  const Assembled<D> a = assemble(c.p, c.start, c.goal);
  const Geometry<D>& g = c.p.geometry();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(c.p.size()), ax(c.p.size());
  for (double& v : x) v = u(rng);
  apply(a.s.system, x, ax);
  auto fixed = [&](const Index<D>& m) {
    const CellState s = a.roles.state[m];
    return s == CellState::kSource || s == CellState::kSink;
  };
  for (std::size_t n = 0; n < c.p.size(); ++n) {
    if (!a.s.system.unknown[n]) continue;
    const Index<D> cell = g.cell_of_index(n);
    double flux = 0.0;
    testing::for_each_face_neighbour(g, cell, [&](const Index<D>& m) {
      const double gf = testing::hm(c.p[cell], c.p[m]);
      flux += gf * (x[n] - (fixed(m) ? 0.0 : x[g.index(m)]));
    });
    EXPECT_NEAR(ax[n], flux, 1e-12) << index_text(cell);
  }
}

TEST(Operator, UnknownSolverIsAUsageError) {
  try {
    make_solver("nope");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
  }
}
#endif

}  // namespace
}  // namespace ghpf
