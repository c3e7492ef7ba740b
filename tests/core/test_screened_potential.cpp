// SPDX-License-Identifier: Apache-2.0
// The risk objective (screened Poisson in the log domain): its guarantees (no local minimum,
// every admissible cell reaches the goal, never into P = 0), its accuracy (Euclidean distance
// on uniform P, Snell refraction, the exact least-risk reference) and the underflow trap, in
// 2D and 3D.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ghpf/baselines/grid_graph.hpp"
#include "ghpf/baselines/least_risk.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "ghpf/solver/stencil.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

PotentialOptions risk_options(double eps_cells = 0.0) {
  PotentialOptions o;
  o.objective = Objective::kRisk;
  o.epsilon_cells = eps_cells;
  return o;
}

// The fitted faces at the screening length docs/benchmarks.md measured best with them.
PotentialOptions fitted_options(double eps_cells = 1.0) {
  PotentialOptions o = risk_options(eps_cells);
  o.risk_faces = RiskFaces::kFitted;
  return o;
}

// Independent of the solver: every admissible non-goal cell has a 4-neighbour, admissible and
// with both P > 0, whose v is strictly lower.
std::size_t local_minima(const FitnessMap& p, const Potential& pot) {
  const GridGeometry& g = p.geometry();
  std::size_t bad = 0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const CellState s = pot.state(i, j);
      if (!is_admissible(s) || s == CellState::kSink) continue;
      bool lower = false;
      const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& o : d) {
        const CellIndex n{i + o[0], j + o[1]};
        if (g.contains(n) && p[n] > 0.0 && is_admissible(pot.state[n]) && pot.v[n] < pot.v(i, j))
          lower = true;
      }
      if (!lower) ++bad;
    }
  }
  return bad;
}

// Smooth graded P in [0.05, 1] with forbidden discs: the prototype's maps (notes, section 0).
FitnessMap graded_with_holes(int n, std::uint32_t seed) {
  FitnessMap p = testing::uniform_map(n, n, 1.0, 1.0 / n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fx = 1.0 + 3.0 * u(rng);
  const double fy = 1.0 + 3.0 * u(rng);
  const double ph = 6.28 * u(rng);
  std::vector<std::array<double, 3>> discs;
  for (int k = 0; k < 5; ++k)
    discs.push_back({0.2 + 0.6 * u(rng), 0.2 + 0.6 * u(rng), 0.05 + 0.06 * u(rng)});
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n;
      const double y = (j + 0.5) / n;
      double v = 0.05 + 0.95 * 0.5 * (1.0 + std::sin(6.28 * fx * x + ph) * std::cos(6.28 * fy * y));
      for (const auto& d : discs) {
        if (std::hypot(x - d[0], y - d[1]) < d[2]) v = 0.0;
      }
      p(i, j) = v;
    }
  }
  // Keep the corners' start and goal regions free.
  for (int j = 0; j < n / 8; ++j) {
    for (int i = 0; i < n / 8; ++i) {
      p(i, j) = std::max(p(i, j), 0.5);
      p(n - 1 - i, n - 1 - j) = std::max(p(n - 1 - i, n - 1 - j), 0.5);
    }
  }
  return p;
}

// A comb: teeth from the south wall and from the north wall in turn, so the way winds.
FitnessMap comb_map(int nx, int ny, double value) {
  FitnessMap p = testing::uniform_map(nx, ny, value);
  for (int i = 3; i < nx - 2; i += 4) {
    const bool from_south = (i / 4) % 2 == 0;
    for (int j = 0; j < ny - 2; ++j) p(i, from_south ? j : ny - 1 - j) = 0.0;
  }
  return p;
}

void expect_every_cell_reaches_goal(const FitnessMap& p, CellIndex goal, const char* what,
                                    const PotentialOptions& options = risk_options()) {
  const Potential pot = solve_screened_potential(p, goal, options);
  EXPECT_EQ(local_minima(p, pot), 0u) << what;
  const PolicyField policy(pot);
  PathTracer tracer(pot, policy);
  const GridGeometry& g = p.geometry();
  std::size_t traced = 0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (!is_admissible(pot.state(i, j))) continue;
      const TracedPath path = tracer.trace(g.cell_center({i, j}), g.cell_center(goal));
      ASSERT_TRUE(path.reached_goal()) << what << " from (" << i << ", " << j << ")";
      const PathMetrics m = evaluate_path(p, path.points);
      ASSERT_GT(m.min_fitness, 0.0) << what << " from (" << i << ", " << j << ")";
      ++traced;
    }
  }
  EXPECT_GT(traced, g.cell_count() / 3) << what;
}

// Maps with obstacles, seeds 1-6, goal (2, 2): no local minimum, v finite everywhere and every
// P = 0 cell forbidden; with `roles`, also cells cut off from the goal excluded, as in the
// harmonic solve, and counted.
void expect_no_local_minimum_on_random_maps(const PotentialOptions& options, bool roles = false) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    FitnessMap p = testing::obstacle_map(48, 36, seed, 0.3);
    p(2, 2) = 1.0;
    const Potential pot = solve_screened_potential(p, {2, 2}, options);
    EXPECT_EQ(local_minima(p, pot), 0u) << "seed " << seed << " eps " << options.epsilon_cells;
    if (roles) {
      EXPECT_GT(pot.unknowns, 0u);
    }
    std::size_t excluded = 0;
    for (std::size_t c = 0; c < p.size(); ++c) {
      const CellState s = pot.state.storage()[c];
      if (s == CellState::kExcluded) ++excluded;
      EXPECT_TRUE(std::isfinite(pot.v.storage()[c]));
      if (p.storage()[c] == 0.0) {
        EXPECT_EQ(s, CellState::kForbidden);
      }
    }
    if (roles) {
      EXPECT_EQ(excluded, pot.excluded_cells);
    }
  }
}

// Steep noise with walls: P = 0 on about a fifth of the n^2 cells, else down to 0.02; (1, 1)
// free for the goal.
FitnessMap steep_noise_map(int n, std::uint32_t seed) {
  FitnessMap p = testing::uniform_map(n, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    const double r = u(rng);
    v = r < 0.2 ? 0.0 : 0.02 + 0.98 * u(rng) * u(rng);
  }
  p(1, 1) = 1.0;
  return p;
}

StencilSystem stencil_of(const FaceConductances& f, int nx, int ny) {
  StencilSystem sys;
  sys.nx = nx;
  sys.ny = ny;
  sys.east = f.east;
  sys.north = f.north;
  return sys;
}

// expect_every_cell_reaches_goal on a random obstacle map, a winding comb and white noise.
void expect_every_cell_reaches_goal_on_three_maps(const PotentialOptions& options) {
  FitnessMap random = testing::obstacle_map(30, 22, 7, 0.25);
  random(27, 19) = 1.0;
  expect_every_cell_reaches_goal(random, {27, 19}, "random", options);
  expect_every_cell_reaches_goal(comb_map(31, 17, 0.6), {29, 8}, "comb", options);
  expect_every_cell_reaches_goal(testing::white_noise_map(26, 20, 3), {13, 10}, "noise", options);
}

// On uniform P over the unit square of n^2 cells, goal (n / 8, n / 8): the relative error of
// v over the straight distance, the worst of three far cells and that of the one along the
// axis.
struct DistanceErrors {
  double worst = 0.0;
  double along = 0.0;
};

DistanceErrors uniform_distance_errors(int n, const PotentialOptions& options) {
  const FitnessMap p = testing::uniform_map(n, n, 1.0, 1.0 / n);
  const GridGeometry& g = p.geometry();
  const CellIndex goal{n / 8, n / 8};
  const Potential pot = solve_screened_potential(p, goal, options);
  const CellIndex along{7 * n / 8, n / 8};
  DistanceErrors e;
  e.along = std::abs(pot.v[along] / norm(g.cell_center(along) - g.cell_center(goal)) - 1.0);
  for (const CellIndex c : {CellIndex{7 * n / 8, 7 * n / 8}, along, CellIndex{n / 2, 7 * n / 8}}) {
    const double d = norm(g.cell_center(c) - g.cell_center(goal));
    e.worst = std::max(e.worst, std::abs(pot.v[c] / d - 1.0));
  }
  return e;
}

// The two-speed half plane at kSnellCells^2: P = 1 below y = 0.5, P = 0.4 above; start (0.15,
// 0.1), goal (0.85, 0.9). The least-risk path is two segments meeting the interface at the x
// that minimises the risk (Snell's law sin a1 / P1 = sin a2 / P2): its risk and that x, with the
// planned path's risk and crossing. Fails (fatally) if the plan does not reach the goal.
constexpr int kSnellCells = 128;

struct SnellCrossing {
  double risk = 0.0;
  double optimum = 0.0;
  double best_x = 0.0;
  double crossing = 0.0;
};

void snell_half_plane(const PotentialOptions& potential, SnellCrossing* out) {
  const int n = kSnellCells;
  FitnessMap p = testing::uniform_map(n, n, 1.0, 1.0 / n);
  for (int j = n / 2; j < n; ++j) {
    for (int i = 0; i < n; ++i) p(i, j) = 0.4;
  }
  const Vec2 start{0.15, 0.1};
  const Vec2 goal{0.85, 0.9};
  PlanOptions options;
  options.potential = potential;
  const PlanResult r = plan(p, start, goal, options);
  ASSERT_TRUE(r.path.reached_goal());
  const auto risk_via = [&](double x) {
    return std::hypot(x - start.x, 0.5 - start.y) / 1.0 +
           std::hypot(goal.x - x, goal.y - 0.5) / 0.4;
  };
  double best_x = start.x;
  for (double x = start.x; x <= goal.x; x += 1e-5) {
    if (risk_via(x) < risk_via(best_x)) best_x = x;
  }
  double crossing = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k + 1 < r.path.points.size(); ++k) {
    const Vec2 a = r.path.points[k];
    const Vec2 b = r.path.points[k + 1];
    if (a.y < 0.5 && b.y >= 0.5) {
      crossing = a.x + (b.x - a.x) * (0.5 - a.y) / (b.y - a.y);
      break;
    }
  }
  out->risk = r.metrics.risk;
  out->optimum = risk_via(best_x);
  out->best_x = best_x;
  out->crossing = crossing;
}

// Plans corner to corner on the 96^2 graded maps with holes, seeds 1-4: each path reaches the
// goal, never into P = 0, with a risk below `bound` x the exact least-risk reference.
void expect_graded_risk_within(const PotentialOptions& potential, double bound) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const int n = 96;
    const FitnessMap p = graded_with_holes(n, seed);
    const GridGeometry& g = p.geometry();
    const CellIndex s{n / 16, n / 16};
    const CellIndex t{n - 1 - n / 16, n - 1 - n / 16};
    PlanOptions options;
    options.potential = potential;
    const PlanResult r = plan(p, g.cell_center(s), g.cell_center(t), options);
    ASSERT_TRUE(r.path.reached_goal());
    const baselines::GridPath ref = baselines::least_risk(p, s, t);
    EXPECT_LT(r.metrics.risk, bound * ref.cost) << "seed " << seed;
    EXPECT_GT(r.metrics.min_fitness, 0.0);
  }
}

// The winding comb of P = 0.02 (99 x 40), goal (1, 1), far end (97, 38): v finite at the far
// end, no local minimum, and the path traced from there reaches the goal, never into P = 0,
// with a risk within 5 % of the least-risk reference. out: v(far) in cells, and over that
// reference's cost.
struct CombTrap {
  double v_far_cells = 0.0;
  double v_over_ref = 0.0;
};

void underflow_comb(const PotentialOptions& options, CombTrap* out) {
  const FitnessMap p = comb_map(99, 40, 0.02);
  const CellIndex goal{1, 1};
  const CellIndex far{97, 38};
  const Potential pot = solve_screened_potential(p, goal, options);
  ASSERT_TRUE(std::isfinite(pot.v[far]));
  const baselines::GridPath ref = baselines::least_risk(p, far, goal);
  out->v_far_cells = pot.v[far] / p.geometry().resolution;
  out->v_over_ref = pot.v[far] / ref.cost;
  EXPECT_EQ(local_minima(p, pot), 0u);
  const PolicyField policy(pot);
  const TracedPath path =
      trace_path(pot, policy, p.geometry().cell_center(far), p.geometry().cell_center(goal));
  ASSERT_TRUE(path.reached_goal());
  const PathMetrics m = evaluate_path(p, path.points);
  EXPECT_GT(m.min_fitness, 0.0);
  EXPECT_LT(m.risk, 1.05 * ref.cost);
}

// The obstacle volume of the 3D tests: 14 x 12 x 10, goal (12, 10, 8), (1, 1, 1) free.
const VoxelIndex kVolumeGoal{12, 10, 8};

FitnessVolume risk_volume() {
  FitnessVolume p = testing::obstacle_volume(14, 12, 10, 3, 0.25);
  p[kVolumeGoal] = 1.0;
  p[VoxelIndex{1, 1, 1}] = 1.0;
  return p;
}

// Admissible voxels other than the sink without an admissible 6-neighbour of strictly lower v.
std::size_t volume_local_minima(const VolumePotential& pot) {
  const VolumeGeometry& g = pot.v.geometry();
  std::size_t bad = 0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const CellState s = pot.state(i, j, k);
        if (!is_admissible(s) || s == CellState::kSink) continue;
        bool lower = false;
        const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const auto& o : d) {
          const VoxelIndex nb{i + o[0], j + o[1], k + o[2]};
          if (g.contains(nb) && is_admissible(pot.state[nb]) && pot.v[nb] < pot.v(i, j, k))
            lower = true;
        }
        if (!lower) ++bad;
      }
    }
  }
  return bad;
}

// Traces from every second admissible voxel (each axis) to kVolumeGoal on the one field: each
// path must reach it (fatal otherwise); out gets their metrics.
void trace_sampled_voxels(const FitnessVolume& p, const VolumePotential& pot,
                          std::vector<PathMetrics>* out) {
  const VolumeGeometry& g = p.geometry();
  const VolumePolicy policy(pot);
  for (int k = 0; k < g.nz; k += 2) {
    for (int j = 0; j < g.ny; j += 2) {
      for (int i = 0; i < g.nx; i += 2) {
        if (!is_admissible(pot.state(i, j, k)) || VoxelIndex{i, j, k} == kVolumeGoal) continue;
        const VolumePath path =
            trace_path(pot, policy, g.cell_center({i, j, k}), g.cell_center(kVolumeGoal));
        ASSERT_TRUE(path.reached_goal());
        out->push_back(evaluate_path(p, path.points));
      }
    }
  }
}

TEST(ScreenedPotential, NoLocalMinimumOnRandomMaps) {
  // Cells cut off from the goal are excluded, as in the harmonic solve, and the rest finite.
  expect_no_local_minimum_on_random_maps(risk_options(), /*roles=*/true);
}

TEST(ScreenedPotential, KernelKeepsTheMaximumPrincipleAfterAnyNumberOfSweeps) {
  // Sweeps from the first pass are not monotone: on these steep noise maps with walls they
  // leave a few cells without a lower neighbour (measured: 2-24 per field), which the repair
  // updates must give one back; without the repair this test fails.
  std::size_t repairs = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const int n = 64;
    const FitnessMap p = steep_noise_map(n, seed);
    const StencilSystem sys = stencil_of(face_conductances(conductivity(p, 2.0, 0.0)), n, n);
    const std::size_t goals[1] = {p.geometry().index(1, 1)};
    for (const int sweeps : {0, 1, 4, 16}) {
      ScreenedOptions o;
      o.max_sweeps = sweeps;
      const ScreenedField field = solve_screened(sys, goals, o);
      EXPECT_EQ(count_local_minima(sys, field.v, goals), 0u) << "seed " << seed;
      repairs += field.repairs;
    }
  }
  EXPECT_GT(repairs, 0u);
}

TEST(ScreenedPotential, EveryAdmissibleCellReachesTheGoalOnRandomCombAndNoiseMaps) {
  expect_every_cell_reaches_goal_on_three_maps(risk_options());
}

TEST(ScreenedPotential, UniformDistanceConvergesToEuclidean) {
  // The unit square at n = 32, 64, 128 cells, eps = 3.5 h: v at a far cell over the straight
  // distance. The error is (eps / 2) ln(r / eps) + O(eps) (a point source in 2D: v ~ -eps ln
  // K0(r / eps)), which shrinks with h, plus the 5-point stencil's anisotropy, O(h^2 / eps^2)
  // = 0.3 % here.
  double previous = std::numeric_limits<double>::infinity();
  for (const int n : {32, 64, 128}) {
    const double worst = uniform_distance_errors(n, risk_options()).worst;
    EXPECT_LT(worst, previous) << "n " << n;
    previous = worst;
  }
  EXPECT_LT(previous, 0.03);
}

TEST(ScreenedPotential, TwoSpeedHalfPlaneRefractsAsSnell) {
  // snell_half_plane's map. Tolerance: the path's risk within 1.5 % of the optimum and the
  // crossing within 4 cells (eps = 3.5 cells smooths the field across the interface by about
  // eps, and the cell-wise P moves the interface by up to half a cell).
  SnellCrossing s;
  ASSERT_NO_FATAL_FAILURE(snell_half_plane(risk_options(), &s));
  EXPECT_LT(s.risk, 1.015 * s.optimum);
  EXPECT_GT(s.risk, 0.99 * s.optimum);
  EXPECT_NEAR(s.crossing, s.best_x, 4.0 / kSnellCells);
}

TEST(ScreenedPotential, RiskWithinTwoPercentOfTheExactReferenceOnGradedMaps) {
  // The bound: 1.02 on these 96^2 graded maps with holes (measured 1.00-1.01; the issue's
  // median target).
  ASSERT_NO_FATAL_FAILURE(expect_graded_risk_within(risk_options(), 1.02));
}

TEST(ScreenedPotential, UnderflowTrapStaysFiniteAndMonotone) {
  // A winding comb of P = 0.02: the least risk to the far end is about 20000 cells' worth, so
  // u = exp(-v / eps) there is about exp(-5700), far below the smallest double.
  CombTrap t;
  ASSERT_NO_FATAL_FAILURE(underflow_comb(risk_options(), &t));
  EXPECT_GT(t.v_far_cells, 3.5 * 745.0);  // u(far) < 1e-323
}

TEST(ScreenedPotential, RefusesOptionsThatMakeNoSense) {
  const FitnessMap p = testing::uniform_map(8, 8);
  PotentialOptions o = risk_options();
  o.gamma = 2.0;
  EXPECT_THROW(
      {
        try {
          solve_potential(p, {1, 1}, {6, 6}, o);
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::kUsage);
          throw;
        }
      },
      Error);
  o = risk_options();
  o.setting = HpfSetting::kBiharmonic;
  EXPECT_THROW(solve_screened_potential(p, {6, 6}, o), Error);
  o = risk_options(-1.0);
  EXPECT_THROW(solve_screened_potential(p, {6, 6}, o), Error);
}

TEST(ScreenedPotential, HarmonicSolveDispatchesAndPlanStartsTakesManyStarts) {
  FitnessMap p = testing::obstacle_map(32, 24, 5, 0.2);
  p(1, 1) = p(30, 22) = p(16, 12) = 1.0;
  const Potential a = solve_potential(p, {1, 1}, {30, 22}, risk_options());
  EXPECT_EQ(a.report.solver, "screened-lse");
  EXPECT_EQ((a.v[CellIndex{30, 22}]), 0.0);
  PlanOptions options;
  options.potential = risk_options();
  const std::vector<Vec2> starts{p.geometry().cell_center({1, 1}),
                                 p.geometry().cell_center({16, 12})};
  const MultiPlanResult m = plan_starts(p, starts, p.geometry().cell_center({30, 22}), options);
  ASSERT_EQ(m.paths.size(), 2u);
  for (const TracedPath& path : m.paths) EXPECT_TRUE(path.reached_goal());
}

TEST(ScreenedPotential, VolumeHasNoLocalMinimumAndPlansThroughObstacles) {
  const FitnessVolume p = risk_volume();
  const VolumePotential pot = solve_screened_potential(p, kVolumeGoal, risk_options());
  const VolumeGeometry& g = p.geometry();
  EXPECT_EQ(volume_local_minima(pot), 0u);
  // Every sampled admissible voxel reaches the goal on the one field, never through P = 0.
  std::vector<PathMetrics> sampled;
  ASSERT_NO_FATAL_FAILURE(trace_sampled_voxels(p, pot, &sampled));
  for (const PathMetrics& m : sampled) {
    EXPECT_TRUE(std::isfinite(m.risk));
    EXPECT_GT(m.min_fitness, 0.0);
  }
  // And through the volume planner, the objective given as an option.
  PlanOptions options;
  options.potential = risk_options();
  const VolumePlanResult r = plan(p, g.cell_center({1, 1, 1}), g.cell_center(kVolumeGoal), options);
  EXPECT_TRUE(r.path.reached_goal());
  EXPECT_EQ(r.potential.report.solver, "screened-lse");
  EXPECT_GT(r.metrics.min_fitness, 0.0);
  EXPECT_GT(sampled.size(), 10u);
}

// ---- RiskFaces::kFitted: the exponentially fitted faces -----------------------------------

namespace fitted {

// A row of n cells of uniform P, goal at cell 0, solved to the fixed point.
std::vector<double> row_solution(int n, double p_value, double eps, RiskFaces faces) {
  const FitnessMap p = testing::uniform_map(n, 1, p_value);
  const FaceConductances f = faces == RiskFaces::kFitted
                                 ? fitted_risk_faces(p, eps)
                                 : face_conductances(conductivity(p, 2.0, 0.0));
  StencilSystem sys;
  sys.nx = n;
  sys.ny = 1;
  sys.east = f.east;
  sys.north = f.north;
  ScreenedOptions o;
  o.epsilon_cells = eps;
  o.max_sweeps = 4000;
  o.tolerance_cells = 1e-12;
  const std::size_t goals[1] = {0};
  return solve_screened(sys, goals, o).v;
}

}  // namespace fitted

TEST(ScreenedPotentialFitted, ConductanceTendsToPSquaredAndNeverCloses) {
  // c / eps -> 0: 1 / c^2 (= P^2 on uniform P); large c / eps: e^{-c / eps} / eps^2; far beyond
  // the double range: kMinFittedConductance, still open.
  EXPECT_NEAR(fitted_risk_conductance(1.0, 1000.0), 1.0, 1e-6);
  EXPECT_NEAR(fitted_risk_conductance(2.0, 1000.0), 0.25, 1e-6);
  EXPECT_NEAR(fitted_risk_conductance(20.0, 1.0) / std::exp(-20.0), 1.0, 1e-6);
  EXPECT_EQ(fitted_risk_conductance(1e6, 1.0), kMinFittedConductance);
  EXPECT_GT(fitted_risk_conductance(1e6, 1.0), 0.0);
}

TEST(ScreenedPotentialFitted, RowCostIsExactForAnyEpsilonWhereTheMeanFacesUnderCost) {
  // Along a uniform row the fitted faces make v grow by exactly c = 1 / P per cell (up to the
  // far end's reflection, negligible in the first half), for eps P far below a cell. The mean
  // faces give eps arccosh(1 + 1 / (2 eps^2 P^2)) per cell: 0.66 of the cost at eps P = 1/5
  // and 0.26 at 1/25 (notes, F2), so the second half of this test fails for them.
  const int n = 200;
  for (const double pv : {1.0, 0.3, 0.05}) {
    for (const double eps : {0.5, 1.0, 3.5}) {
      const std::vector<double> v = fitted::row_solution(n, pv, eps, RiskFaces::kFitted);
      for (int k = 1; k <= n / 2; ++k) {
        ASSERT_NEAR(v[k] / k, 1.0 / pv, 1e-6 / pv) << "P " << pv << " eps " << eps << " k " << k;
      }
      const std::vector<double> mean = fitted::row_solution(n, pv, eps, RiskFaces::kMean);
      const double per_cell = eps * std::acosh(1.0 + 1.0 / (2.0 * eps * eps * pv * pv));
      EXPECT_NEAR(mean[n / 2] / (n / 2), per_cell, 1e-6 * per_cell);
      if (eps * pv <= 0.25) {
        EXPECT_LT(mean[n / 2], 0.7 * v[n / 2]) << "P " << pv << " eps " << eps;
      }
    }
  }
}

TEST(ScreenedPotentialFitted, NoLocalMinimumOnRandomMapsAtSmallEpsilon) {
  for (const double eps : {0.5, 1.0, 3.5})
    expect_no_local_minimum_on_random_maps(fitted_options(eps));
}

TEST(ScreenedPotentialFitted, KernelKeepsTheMaximumPrincipleAfterAnyNumberOfSweeps) {
  // Steep noise with walls, P down to 0.02 (faces of cost up to 50 cells, e^{-50} at eps = 1).
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const int n = 64;
    const FitnessMap p = steep_noise_map(n, seed);
    const StencilSystem sys = stencil_of(fitted_risk_faces(p, 1.0), n, n);
    const std::size_t goals[1] = {p.geometry().index(1, 1)};
    for (const int sweeps : {0, 1, 4, 16}) {
      ScreenedOptions o;
      o.epsilon_cells = 1.0;
      o.max_sweeps = sweeps;
      const ScreenedField field = solve_screened(sys, goals, o);
      EXPECT_EQ(count_local_minima(sys, field.v, goals), 0u) << "seed " << seed;
    }
  }
}

TEST(ScreenedPotentialFitted, EveryAdmissibleCellReachesTheGoalOnRandomCombAndNoiseMaps) {
  for (const double eps : {0.5, 1.0})
    expect_every_cell_reaches_goal_on_three_maps(fitted_options(eps));
}

TEST(ScreenedPotentialFitted, UniformDistanceConvergesToEuclidean) {
  // v over the straight distance at three far cells of the unit square, n = 32, 64, 128. At
  // eps = 1 cell the axis read-out carries only the point source's (eps / 2) ln(r / eps), which
  // shrinks with h (measured 3.6, 0.8, 0.2 %); the diagonal keeps most of the 5-point stencil's
  // grid bias, which h / eps = 1 does not shrink (worst of the three: 6.0, 3.9, 3.1 %). At eps
  // = 3.5 cells: 3.1, 2.2, 1.3 %.
  for (const double eps : {1.0, 3.5}) {
    double previous = std::numeric_limits<double>::infinity();
    double previous_along = previous;
    for (const int n : {32, 64, 128}) {
      const DistanceErrors e = uniform_distance_errors(n, fitted_options(eps));
      EXPECT_LT(e.worst, previous) << "eps " << eps << " n " << n;
      EXPECT_LT(e.along, previous_along) << "eps " << eps << " n " << n;
      previous = e.worst;
      previous_along = e.along;
    }
    EXPECT_LT(previous, eps == 1.0 ? 0.035 : 0.015) << "eps " << eps;
    EXPECT_LT(previous_along, 0.005) << "eps " << eps;
  }
}

TEST(ScreenedPotentialFitted, TwoSpeedHalfPlaneRefractsAsSnell) {
  // As the mean faces' test, at eps = 1 cell. The risk holds (measured 1.0103 of the optimum),
  // but the crossing does not sharpen: the 5-point stencil's grid bias at eps = h pulls the
  // path's directions towards the axes and diagonals, and the path crosses 7 cells east of
  // Snell's point (0.768 against 0.712; the risk is flat there). Bound: 9 cells.
  SnellCrossing s;
  ASSERT_NO_FATAL_FAILURE(snell_half_plane(fitted_options(), &s));
  EXPECT_LT(s.risk, 1.015 * s.optimum);
  EXPECT_GT(s.risk, 0.99 * s.optimum);
  EXPECT_NEAR(s.crossing, s.best_x, 9.0 / kSnellCells);
}

TEST(ScreenedPotentialFitted, RiskWithinTwoPercentOfTheExactReferenceOnGradedMaps) {
  ASSERT_NO_FATAL_FAILURE(expect_graded_risk_within(fitted_options(), 1.02));
}

TEST(ScreenedPotentialFitted, UnderflowTrapStaysFiniteAndMonotone) {
  // The comb of P = 0.02 at eps = 1: every face costs 50 cells (conductance e^{-50}), and v at
  // the far end reads out the least risk of the way, about 49000 cells' worth (measured 1.034 x
  // the 16-connected optimum), so u = e^{-v / eps} there is about e^{-51000}.
  CombTrap t;
  ASSERT_NO_FATAL_FAILURE(underflow_comb(fitted_options(), &t));
  EXPECT_GT(t.v_far_cells, 745.0 * 50);  // u(far) < (1e-323)^50
  EXPECT_NEAR(t.v_over_ref, 1.0, 0.05);
}

TEST(ScreenedPotentialFitted, VolumeHasNoLocalMinimumAndPlansThroughObstacles) {
  // The same code in 3D: the fitted faces along the three axes (7-point stencil).
  const FitnessVolume p = risk_volume();
  const VolumePotential pot = solve_screened_potential(p, kVolumeGoal, fitted_options());
  const VolumePotential mean = solve_screened_potential(p, kVolumeGoal, risk_options(1.0));
  bool differs = false;
  for (std::size_t c = 0; c < p.size(); ++c) {
    const CellState s = pot.state.storage()[c];
    if (is_admissible(s) && s != CellState::kSink && pot.v.storage()[c] != mean.v.storage()[c])
      differs = true;
  }
  EXPECT_EQ(volume_local_minima(pot), 0u);
  EXPECT_TRUE(differs);  // the option reaches the volume's solve
  std::vector<PathMetrics> sampled;
  ASSERT_NO_FATAL_FAILURE(trace_sampled_voxels(p, pot, &sampled));
  for (const PathMetrics& m : sampled) EXPECT_GT(m.min_fitness, 0.0);
  EXPECT_GT(sampled.size(), 10u);
}

// ---- RiskFaces::kFitted9: the fitted faces on the 9-point stencil (maps) --------------------

PotentialOptions fitted9_options(double eps_cells = 0.5) {
  PotentialOptions o = risk_options(eps_cells);
  o.risk_faces = RiskFaces::kFitted9;
  return o;
}

// The grid bias of the read-out on uniform P: the spread max - min of v / d over the cells of
// a ring 0.3-0.45 of the side from the goal at the centre (every direction; the point source's
// radial term is nearly the same all round the ring).
double ring_spread(int n, const PotentialOptions& options) {
  const FitnessMap p = testing::uniform_map(n, n, 1.0, 1.0 / n);
  const GridGeometry& g = p.geometry();
  const CellIndex goal{n / 2, n / 2};
  const Potential pot = solve_screened_potential(p, goal, options);
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double d = norm(g.cell_center({i, j}) - g.cell_center(goal));
      if (d < 0.3 || d > 0.45) continue;
      lo = std::min(lo, pot.v(i, j) / d);
      hi = std::max(hi, pot.v(i, j) / d);
    }
  }
  return hi - lo;
}

TEST(ScreenedPotentialFitted9, WeightsTendToTheIsotropicNinePointStencil) {
  // c / eps -> 0: diagonal P^2 / 6 and axis P^2 - 2 P^2 / 6 = 2 P^2 / 3; large c / eps: the
  // diagonal decays as e^{-sqrt 2 c / eps}, the cost of the longer move.
  const double eps = 1000.0;
  EXPECT_NEAR(fitted_diagonal_conductance(1.0, eps), 1.0 / 6.0, 1e-4);
  EXPECT_NEAR(fitted_risk_conductance(1.0, eps) - 2.0 * fitted_diagonal_conductance(1.0, eps),
              2.0 / 3.0, 1e-4);
  EXPECT_NEAR(fitted_diagonal_conductance(2.0, eps), 1.0 / 24.0, 1e-4);
  const double big = fitted_diagonal_conductance(30.0, 1.0);
  EXPECT_NEAR(std::log(big), -std::sqrt(2.0) * 30.0, 1e-3 * 30.0);
  EXPECT_GT(fitted_diagonal_conductance(1e6, 1.0), 0.0);
  for (const double x : {0.01, 0.3, 1.0, 3.0, 10.0, 39.9, 40.1, 100.0}) {
    const double d = fitted_diagonal_conductance(x, 1.0);
    EXPECT_GT(d, 0.0) << x;
    EXPECT_LT(2.0 * d, fitted_risk_conductance(x, 1.0)) << x;  // the axis stays positive
  }
}

TEST(ScreenedPotentialFitted9, RemovesMostOfTheGridBiasAtSmallEpsilon) {
  // The ring spread of v / d at 96^2 (ring_spread), 9-point against 5-point fitted faces at
  // the same eps: measured 0.015 against 0.086 at eps = 0.5 cells, 0.029 against 0.055 at 1.
  for (const double eps : {0.5, 1.0}) {
    const double five = ring_spread(96, fitted_options(eps));
    const double nine = ring_spread(96, fitted9_options(eps));
    EXPECT_LT(nine, 0.6 * five) << "eps " << eps;
    EXPECT_LT(nine, 0.035) << "eps " << eps;
  }
}

TEST(ScreenedPotentialFitted9, NoLocalMinimumOnRandomAndNoiseMaps) {
  // The guarantee is about face neighbours; a 9-point update is only above its lowest
  // neighbour, which may be a diagonal one, so these maps need the lift (counted).
  for (const double eps : {0.5, 1.0}) expect_no_local_minimum_on_random_maps(fitted9_options(eps));
  std::size_t repairs = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const int n = 64;
    const FitnessMap p = steep_noise_map(n, seed);
    const NinePointFaces f = fitted_nine_point_faces(p, 0.5);
    const StencilSystem sys = stencil_of(f.axis, n, n);
    const std::size_t goals[1] = {p.geometry().index(1, 1)};
    for (const int sweeps : {0, 1, 4, 16}) {
      ScreenedOptions o;
      o.epsilon_cells = 0.5;
      o.max_sweeps = sweeps;
      o.northeast = f.northeast;
      o.northwest = f.northwest;
      const ScreenedField field = solve_screened(sys, goals, o);
      EXPECT_EQ(count_local_minima(sys, field.v, goals), 0u) << "seed " << seed;
      repairs += field.repairs;
    }
  }
  EXPECT_GT(repairs, 0u);  // measured: 3693 cells lifted over the 16 fields
}

TEST(ScreenedPotentialFitted9, EveryAdmissibleCellReachesTheGoalOnRandomCombAndNoiseMaps) {
  for (const double eps : {0.5, 1.0})
    expect_every_cell_reaches_goal_on_three_maps(fitted9_options(eps));
}

TEST(ScreenedPotentialFitted9, OneCellCorridorIsCostedAsARow) {
  // A one-cell corridor has every 2 x 2 block closed, so its axis faces keep the row's fitted
  // conductance and v grows by exactly 1 / P per cell, as with the 5-point fitted faces.
  FitnessMap p = testing::uniform_map(120, 3, 0.0);
  for (int i = 0; i < 120; ++i) p(i, 1) = 0.25;
  const Potential pot = solve_screened_potential(p, {0, 1}, fitted9_options(0.5));
  const double h = p.geometry().resolution;
  for (int i = 1; i <= 60; ++i) {
    ASSERT_NEAR((pot.v[CellIndex{i, 1}]) / (h * i), 4.0, 1e-6) << i;
  }
}

TEST(ScreenedPotentialFitted9, SnellRiskAndGradedMapsAndUnderflow) {
  // At eps = 0.5 cells. Snell: measured risk 1.0008 x the optimum and the crossing 0.8 cell
  // from Snell's point (the 5-point fitted faces at eps = 1: 7 cells); bound 4 cells. Graded
  // maps: 0.992-0.999 of the 16-connected optimum (the path is any-angle); bound 1.02.
  SnellCrossing s;
  ASSERT_NO_FATAL_FAILURE(snell_half_plane(fitted9_options(), &s));
  EXPECT_LT(s.risk, 1.015 * s.optimum);
  EXPECT_NEAR(s.crossing, s.best_x, 4.0 / kSnellCells);
  ASSERT_NO_FATAL_FAILURE(expect_graded_risk_within(fitted9_options(), 1.02));
  CombTrap t;
  ASSERT_NO_FATAL_FAILURE(underflow_comb(fitted9_options(), &t));
  EXPECT_NEAR(t.v_over_ref, 1.0, 0.05);
}

TEST(ScreenedPotentialFitted9, VolumesRefuseIt) {
  const FitnessVolume p = testing::obstacle_volume(8, 8, 8, 3, 0.0);
  EXPECT_THROW(
      {
        try {
          solve_screened_potential(p, VoxelIndex{6, 6, 6}, fitted9_options());
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::kUsage);
          throw;
        }
      },
      Error);
}

}  // namespace
}  // namespace ghpf
