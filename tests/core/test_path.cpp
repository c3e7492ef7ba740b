// SPDX-License-Identifier: Apache-2.0
// The path guarantees on maps and volumes, each body written once over the dimension: never
// enters P = 0 (Prop. 1), reaches the target from every admissible start (Prop. 6), smooth
// (straight in a uniform medium), and convergent under grid refinement. The per-dimension
// problems come from PathProblems<D>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/metrics/path_distance.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "path/descent.hpp"
#include "problems.hpp"

#include "guarantees.hpp"

namespace ghpf {
namespace {

using testing::corner;
using testing::expect_reaches_goal_from_everywhere;
using testing::point;

using testing::Case;

/// The problems each body runs on, per dimension.
template <int D>
struct PathProblems;

template <>
struct PathProblems<2> {
  /// Random obstacles at density fraction_step * seed, seeds 1 to 6 (graded P on odd seeds).
  static FitnessMap random(std::uint32_t seed) {
    return testing::obstacle_map(32, 24, seed, 0.08 * seed, 0.0, seed % 2 == 1);
  }
  static constexpr int kMinRandomSolved = 0;  // no floor on the maps solved
  static Case<2> dead_ends() {
    // A comb: dead-end corridors (where V is flat: a plateau, no descent direction) off a main
    // corridor, and walls with convex corners.
    FitnessMap p = testing::uniform_map(31, 21, 0.0);
    for (int i = 1; i < 30; ++i) p(i, 2) = 1.0;  // main corridor
    for (int i = 2; i < 30; i += 4) {
      for (int j = 3; j < 19; ++j) p(i, j) = 1.0;  // teeth
    }
    for (int j = 2; j < 20; ++j) p(29, j) = 1.0;
    return {"comb", p, {1, 2}, {29, 19}};
  }
  static Case<2> graded_noise() {
    FitnessMap p = testing::white_noise_map(30, 30, 21);
    p.geometry().resolution = 0.05;
    p.geometry().origin = {-3.0, 7.5};
    return {"noise", p, {3, 3}, {26, 25}};
  }
  /// A uniform square, source and sink on the diagonal; the length tolerance of the straight
  /// streamline.
  static constexpr int kUniformSide = 64, kUniformFrom = 5, kUniformTo = 58;
  static constexpr double kStraightTolerance = 0.5;
  /// The refinement study: the grids, the risky hill's centre (below the straight line, so that
  /// the path bows above it) and the bound on the last Hausdorff distance.
  static std::vector<int> refinements() { return {32, 64, 128, 256}; }
  static Vec2 hill() { return {0.5, 0.3}; }
  static constexpr double kFinestDistance = 0.01;  // a hundredth of the domain
};

template <>
struct PathProblems<3> {
  static FitnessVolume random(std::uint32_t seed) {
    return testing::obstacle_volume(12, 10, 8, seed, 0.06 * seed, seed % 2 == 1);
  }
  static constexpr int kMinRandomSolved = 4;
  static Case<3> dead_ends() {
    // A building of floors joined by one shaft each, alternating ends, with dead-end rooms off
    // the corridors: flat V (no descent direction), convex wall edges and corners, diagonal walls.
    FitnessVolume p = testing::uniform_volume(13, 7, 9, 0.0);
    for (int floor = 0; floor < 4; ++floor) {
      const int k = 2 * floor + 1;
      for (int i = 1; i < 12; ++i) p(i, 1, k) = 1.0;  // corridor
      for (int i = 2; i < 12; i += 3) {
        for (int j = 2; j < 6; ++j) p(i, j, k) = 1.0;  // dead-end rooms
      }
      if (floor < 3) p(floor % 2 == 0 ? 11 : 1, 1, k + 1) = 1.0;  // shaft to the next floor
    }
    p(5, 5, 3) = p(6, 4, 3) = 1.0;  // two voxels touching only along an edge
    return {"floors", p, {1, 1, 1}, {11, 5, 7}};
  }
  static Case<3> graded_noise() {
    FitnessVolume p = testing::obstacle_volume(10, 10, 10, 11, 0.0);
    p.geometry().resolution = 0.05;
    p.geometry().origin = {-3.0, 7.5, 100.0};
    return {"noise", p, {1, 1, 1}, {8, 8, 8}};
  }
  static constexpr int kUniformSide = 24, kUniformFrom = 3, kUniformTo = 20;
  static constexpr double kStraightTolerance = 0.3;
  static std::vector<int> refinements() { return {12, 24, 48}; }
  static Vec3 hill() { return {0.5, 0.35, 0.5}; }
  static constexpr double kFinestDistance = 0.02;
};

template <class T>
class Path : public ::testing::Test {};
TYPED_TEST_SUITE(Path, testing::BothDimensions);

TYPED_TEST(Path, ReachesGoalFromEveryAdmissibleCellOfRandomGrids) {
  constexpr int D = TypeParam::value;
  int solved = 0;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    Fitness<D> p = PathProblems<D>::random(seed);
    const Geometry<D>& g = p.geometry();
    Index<D> s = corner<D>(1), t{};
    for (int axis = 0; axis < D; ++axis) t[axis] = g.extent(axis) - 2;
    // Keep the ends from being sealed in most seeds: the end cells and their neighbours along x.
    Index<D> s_next = s, t_next = t;
    s_next.i += 1;
    t_next.i -= 1;
    p[s] = p[t] = p[s_next] = p[t_next] = 1.0;
    try {
      expect_reaches_goal_from_everywhere(p, s, t, "seed " + std::to_string(seed));
      ++solved;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kNoPath);
    }
  }
  EXPECT_GE(solved, PathProblems<D>::kMinRandomSolved);
}

TYPED_TEST(Path, ReachesGoalOutOfDeadEndsAndRoundCorners) {
  constexpr int D = TypeParam::value;
  const Case<D> c = PathProblems<D>::dead_ends();
  expect_reaches_goal_from_everywhere(c.p, c.start, c.goal, c.name);
}

TYPED_TEST(Path, GradedNoiseAndNonUnitResolution) {
  constexpr int D = TypeParam::value;
  const Case<D> c = PathProblems<D>::graded_noise();
  expect_reaches_goal_from_everywhere(c.p, c.start, c.goal, c.name);
}

// Smoothness: in a uniform square (cube) with the source and sink on the diagonal the streamline
// is the straight diagonal; the traced path must not zig-zag around it.
TYPED_TEST(Path, StraightInUniformMedium) {
  constexpr int D = TypeParam::value;
  using Problems = PathProblems<D>;
  const Fitness<D> p(testing::cube<D>(Problems::kUniformSide), 1.0);
  const BasicPotential<D> pot =
      solve_potential(p, corner<D>(Problems::kUniformFrom), corner<D>(Problems::kUniformTo));
  const Policy<D> policy(pot);
  const BasicTracedPath<D> path = trace_path(pot, policy, point<D>(Problems::kUniformFrom + 0.5),
                                             point<D>(Problems::kUniformTo + 0.5));
  EXPECT_EQ(path.fallback_steps, 0);
  const PathMetrics m = evaluate_path(p, path.points);
  EXPECT_NEAR(m.length, std::sqrt(double(D)) * (Problems::kUniformTo - Problems::kUniformFrom),
              Problems::kStraightTolerance);
  EXPECT_LT(m.total_turning, 0.05);
  EXPECT_NEAR(m.risk, m.length, 1e-9);  // P = 1: risk is length (eq. 5)
  if constexpr (D == 2) {
    // Off the diagonal, the streamlines bow outwards, and must still turn one way only.
    const TracedPath bow = trace_path(pot, policy, {20.5, 5.5}, {58.5, 58.5});
    const PathMetrics mb = evaluate_path(p, bow.points);
    double signed_turning = 0.0;
    for (std::size_t k = 1; k + 1 < bow.points.size(); ++k) {
      const Vec2 a = bow.points[k] - bow.points[k - 1];
      const Vec2 b = bow.points[k + 1] - bow.points[k];
      signed_turning += std::atan2(a.x * b.y - a.y * b.x, dot(a, b));
    }
    EXPECT_EQ(bow.fallback_steps, 0);
    EXPECT_LT(mb.total_turning, 1.2 * std::abs(signed_turning) + 0.05);  // no back-and-forth
  }
}

// The traced path converges as the grid is refined: the same smooth P sampled at h, h/2, ...
TYPED_TEST(Path, ConvergesUnderRefinement) {
  constexpr int D = TypeParam::value;
  using Problems = PathProblems<D>;
  auto trace_at = [](int n) {
    Fitness<D> p(testing::cube<D>(n, 1.0 / n), 1.0);
    const Vec<D> hill = Problems::hill();
    for (std::size_t c = 0; c < p.size(); ++c) {
      const Index<D> cell = p.geometry().cell_of_index(c);
      double r2 = 0.0;
      for (int axis = 0; axis < D; ++axis) {
        const double x = (cell[axis] + 0.5) / n - hill[axis];
        r2 += x * x;
      }
      p.storage()[c] = 1.0 - 0.9 * std::exp(-r2 / 0.02);  // a risky hill below the straight line
    }
    Vec<D> s = point<D>(0.5), t = point<D>(0.5);
    s.x = 0.15;
    t.x = 0.85;
    const BasicPlanResult<D> r = plan(p, s, t);
    EXPECT_EQ(r.path.fallback_steps, 0) << n;
    // Away from the start and goal cells the path keeps clear of the risky hill: it bows north.
    EXPECT_GT(r.path.points[r.path.points.size() / 2].y, 0.52) << n;
    return r.path.points;
  };
  std::vector<std::vector<Vec<D>>> paths;
  for (const int n : Problems::refinements()) paths.push_back(trace_at(n));
  std::vector<double> d;
  std::string distances;
  for (std::size_t k = 0; k + 1 < paths.size(); ++k) {
    d.push_back(hausdorff_distance<D>(paths[k], paths[k + 1]));
    if (k > 0) distances += ' ';
    distances += std::to_string(d.back());
  }
  for (std::size_t k = 0; k + 1 < d.size(); ++k) EXPECT_LT(d[k + 1], d[k]) << distances;
  EXPECT_LT(d.back(), Problems::kFinestDistance) << distances;
  ::testing::Test::RecordProperty("hausdorff", distances);
}

TEST(VolumePath, StartOutsideOrForbiddenIsRefused) {
  FitnessVolume p = testing::uniform_volume(5, 5, 5);
  p(2, 2, 2) = 0.0;
  EXPECT_THROW((void)plan(p, {0.5, 0.5, 5.5}, {4.5, 4.5, 4.5}), Error);
  const VolumePotential pot = solve_potential(p, {0, 0, 0}, {4, 4, 4});
  const VolumePolicy policy(pot);
  try {
    (void)trace_path(pot, policy, {2.5, 2.5, 2.5}, {4.5, 4.5, 4.5});
    ADD_FAILURE() << "traced from a forbidden voxel";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidProblem);
  }
}

// The descent tree as it was first written (cell indices rebuilt per move, move_is_clear per
// neighbour): build_descent_tree, which tests a move with precomputed index steps, must give
// the same tree, since every path's fallback follows it.
template <int D>
std::vector<std::int64_t> reference_descent_tree(const BasicPotential<D>& potential) {
  const Geometry<D>& g = potential.v.geometry();
  const std::vector<double>& v = potential.v.storage();
  const std::size_t n = g.cell_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> ridge(n, kInf), length(n, kInf);
  std::vector<std::int64_t> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0);
  struct Entry {
    double ridge;
    double length;
    std::size_t cell;
    bool operator>(const Entry& o) const {
      return ridge != o.ridge ? ridge > o.ridge : length > o.length;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const std::size_t goal = g.index(potential.goal);
  ridge[goal] = v[goal];
  length[goal] = 0.0;
  parent[goal] = static_cast<std::int64_t>(goal);
  heap.push({ridge[goal], 0.0, goal});
  auto admissible = [&](const Index<D>& c) {
    return g.contains(c) && is_admissible(potential.state[c]);
  };
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if (done[e.cell]) continue;
    done[e.cell] = 1;
    const Index<D> c = g.cell_of_index(e.cell);
    Index<D> offset{};
    for (int axis = 0; axis < D; ++axis) offset[axis] = -1;
    while (true) {
      bool zero = true;
      Index<D> m = c;
      int moved = 0;
      for (int axis = 0; axis < D; ++axis) {
        m[axis] += offset[axis];
        zero = zero && offset[axis] == 0;
        moved += offset[axis] * offset[axis];
      }
      if (!zero && admissible(m) && detail::move_is_clear(potential, c, m) && !done[g.index(m)]) {
        const std::size_t k = g.index(m);
        const double r = std::max(e.ridge, v[k]);
        const double len = e.length + (moved == 1 ? 1.0 : std::sqrt(static_cast<double>(moved)));
        if (r < ridge[k] || (r == ridge[k] && len < length[k])) {
          ridge[k] = r;
          length[k] = len;
          parent[k] = static_cast<std::int64_t>(e.cell);
          heap.push({r, len, k});
        }
      }
      int axis = 0;
      while (axis < D && offset[axis] == 1) offset[axis++] = -1;
      if (axis == D) break;
      ++offset[axis];
    }
  }
  return parent;
}

template <int D>
void expect_reference_tree(int n, std::uint32_t seed) {
  Geometry<D> g{};
  g.nx = g.ny = n;
  if constexpr (D == 3) g.nz = n;
  g.resolution = 1.0;
  Fitness<D> p(g, 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& x : p.storage()) x = u(rng) < 0.15 ? 0.0 : 0.1 + 0.9 * u(rng);
  Index<D> goal{};
  for (int axis = 0; axis < D; ++axis) goal[axis] = n / 2;
  p[goal] = 1.0;
  for (const HpfSetting setting : {HpfSetting::kDirichlet, HpfSetting::kNeumannInflow}) {
    PotentialOptions o;
    o.setting = setting;
    const BasicPotential<D> potential = solve_goal_potential(p, goal, o);
    EXPECT_EQ(detail::build_descent_tree(potential), reference_descent_tree(potential))
        << D << "D seed " << seed << " " << hpf_setting_name(setting);
  }
}

TEST(DescentTree, IsTheReferenceDijkstraIn2DAnd3D) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    expect_reference_tree<2>(41, seed);
    expect_reference_tree<3>(13, seed);
  }
}

}  // namespace
}  // namespace ghpf
