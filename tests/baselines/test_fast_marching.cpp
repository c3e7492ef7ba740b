// SPDX-License-Identifier: Apache-2.0
// Fast marching against analytic travel times, with the order of convergence measured under
// refinement, and its geodesic against the risk it promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

#include "core/problems.hpp"
#include "ghpf/baselines/astar.hpp"
#include "ghpf/baselines/fast_marching.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"

namespace ghpf::baselines {
namespace {

// The unit square on n x n cells, P from a function of the cell centre.
FitnessMap unit_square(int n, const std::function<double(Vec2)>& fitness) {
  FitnessMap p(GridGeometry{n, n, 1.0 / n, {0.0, 0.0}});
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) p(i, j) = fitness(p.geometry().cell_center({i, j}));
  }
  return p;
}

// Largest |T - exact| over the cells that were marched (not seeded with the exact value).
double max_error(const TravelTimes& t, const std::function<double(Vec2)>& exact) {
  const GridGeometry& g = t.t.geometry();
  double worst = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const Vec2 x = g.cell_center({i, j});
      if (t.seeded[g.index(i, j)]) continue;
      worst = std::max(worst, std::abs(t.t(i, j) - exact(x)));
    }
  }
  return worst;
}

struct Convergence {
  std::vector<double> errors;
  double order() const { return std::log2(errors[errors.size() - 2] / errors.back()); }
};

Convergence refine(const std::function<double(Vec2)>& fitness,
                   const std::function<double(Vec2)>& exact, Vec2 source, int order,
                   double exact_radius) {
  Convergence c;
  for (const int n : {40, 80, 160}) {
    FastMarchingOptions options;
    options.order = order;
    options.exact_radius = exact_radius;
    const TravelTimes t = fast_marching(unit_square(n, fitness), source, options);
    c.errors.push_back(max_error(t, exact));
  }
  return c;
}

void report(const char* what, const Convergence& c) {
  std::cout << what << ": max errors";
  for (const double e : c.errors) std::cout << ' ' << e;
  std::cout << ", order " << c.order() << '\n';
}

// The source sits at a cell centre at every refinement (n a multiple of 8).
constexpr Vec2 kSource{0.3125, 0.5625};

TEST(FastMarching, UniformSpeedConvergesToTheDistance) {
  const auto one = [](Vec2) { return 1.0; };
  const auto distance = [](Vec2 x) { return norm(x - kSource); };
  const Convergence first = refine(one, distance, kSource, 1, 0.0);
  const Convergence first_disc = refine(one, distance, kSource, 1, 0.1);
  const Convergence second = refine(one, distance, kSource, 2, 0.1);
  report("uniform, first order", first);
  report("uniform, first order, exact disc", first_disc);
  report("uniform, second order, exact disc", second);
  EXPECT_GT(first.order(), 0.7);
  EXPECT_GT(first_disc.order(), 0.85);
  EXPECT_GT(second.order(), 1.7);
  EXPECT_LT(second.errors.back(), 0.1 * first_disc.errors.back());
}

TEST(FastMarching, UniformSlownessScalesTheTime) {
  FastMarchingOptions options;
  options.order = 2;
  const TravelTimes fast =
      fast_marching(unit_square(32, [](Vec2) { return 1.0; }), kSource, options);
  const TravelTimes slow =
      fast_marching(unit_square(32, [](Vec2) { return 0.25; }), kSource, options);
  for (std::size_t k = 0; k < fast.t.size(); ++k) {
    EXPECT_NEAR(slow.t.storage()[k], 4.0 * fast.t.storage()[k], 1e-12);
  }
}

// P = 1 for x < 1/2 (the source side), P = 1/2 beyond. A point in the slow half is reached along
// a refracted ray (Snell's law): T = min over the crossing height y of |s - (1/2, y)| +
// 2 |(1/2, y) - x|, a convex function of y.
double two_speed_time(Vec2 x) {
  if (x.x < 0.5) return norm(x - kSource);
  double lo = -2.0, hi = 3.0;
  const auto f = [&](double y) {
    return norm(Vec2{0.5, y} - kSource) + 2.0 * norm(x - Vec2{0.5, y});
  };
  for (int k = 0; k < 100; ++k) {
    const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
    (f(a) < f(b) ? hi : lo) = (f(a) < f(b) ? b : a);
  }
  return f(0.5 * (lo + hi));
}

TEST(FastMarching, TwoSpeedHalfPlaneConvergesToTheRefractedTime) {
  const auto two = [](Vec2 x) { return x.x < 0.5 ? 1.0 : 0.5; };
  const Convergence first = refine(two, two_speed_time, kSource, 1, 0.1);
  const Convergence second = refine(two, two_speed_time, kSource, 2, 0.1);
  report("two speeds, first order", first);
  report("two speeds, second order", second);
  EXPECT_GT(first.order(), 0.8);
  EXPECT_GT(second.order(), 0.8);
  EXPECT_LT(second.errors.back(), first.errors.back());
}

TEST(Geodesic, StraightOnUniformGround) {
  const FitnessMap p = testing::uniform_map(60, 40, 1.0, 0.5);
  const Vec2 start{1.2, 1.3}, goal{28.1, 18.4};
  const FastMarchingPath path = fast_marching_path(p, start, goal, 2);
  const PathMetrics m = evaluate_path(p, path.points);
  EXPECT_NEAR(m.length, norm(goal - start), 5e-4 * norm(goal - start));
  EXPECT_NEAR(m.risk, path.travel_time + norm(start - p.geometry().cell_center({2, 2})), 0.05);
  // Off the straight line by less than 0.4 cells anywhere (measured: 0.34). The one-sided
  // gradient bends the descent towards the grid axes a little and wiggles by about 1e-3 rad per
  // step: 0.23 rad of total turning here, where the exact path has none.
  const Vec2 along = (1.0 / norm(goal - start)) * (goal - start);
  for (const Vec2 x : path.points) {
    const Vec2 d = x - start;
    EXPECT_LT(std::abs(d.x * along.y - d.y * along.x), 0.4 * 0.5);
  }
  EXPECT_EQ(path.points.front(), start);
  EXPECT_EQ(path.points.back(), goal);
}

TEST(Geodesic, RefractsAcrossTheTwoSpeedInterface) {
  const FitnessMap p = unit_square(160, [](Vec2 x) { return x.x < 0.5 ? 1.0 : 0.5; });
  for (const Vec2 start : {Vec2{0.9, 0.1}, Vec2{0.8, 0.95}, Vec2{0.6, 0.5}}) {
    const FastMarchingPath path = fast_marching_path(p, start, kSource, 2);
    const PathMetrics m = evaluate_path(p, path.points);
    std::cout << "refracted: risk " << m.risk << " vs exact " << two_speed_time(start) << " T "
              << path.travel_time << '\n';
    EXPECT_NEAR(m.risk, two_speed_time(start), 5e-3 * two_speed_time(start));
  }
}

// On white-noise obstacle maps (P from 0.05 to 1 cell by cell) the cell-centred T is far from
// the continuous optimum (it charges each cell's own 1/P for the whole step), yet the geodesic is
// a real path: never through a wall, and within 15 % of the least-risk 8-connected path.
TEST(Geodesic, NeverThroughWallsAndCloseToTheGridOptimum) {
  int compared = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    FitnessMap p = testing::obstacle_map(48, 36, seed, 0.2);
    const CellIndex s{1, 1}, t{46, 34};
    p[s] = p[t] = 1.0;
    const Vec2 start = p.geometry().cell_center(s), goal = p.geometry().cell_center(t);
    double grid_cost = 0.0;
    try {
      grid_cost = astar(p, s, t).cost;
    } catch (const Error&) {
      continue;
    }
    for (const int order : {1, 2}) {
      const FastMarchingPath path = fast_marching_path(p, start, goal, order);
      const PathMetrics m = evaluate_path(p, path.points);
      EXPECT_GT(m.min_fitness, 0.0) << "seed " << seed << " order " << order;
      EXPECT_LT(m.risk, 1.15 * grid_cost) << "seed " << seed << " order " << order;
      ++compared;
    }
  }
  EXPECT_GE(compared, 6);
}

}  // namespace
}  // namespace ghpf::baselines
