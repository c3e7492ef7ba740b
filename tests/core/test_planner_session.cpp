// SPDX-License-Identifier: Apache-2.0
// The planner session (issue 20): after any sequence of changes its field and path are a fresh
// plan's (the field to the solver's tolerance, the path within 0.1 cell), it reuses what the
// changes left valid, and a bad call changes nothing. One test body runs on maps and volumes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "dimensions.hpp"
#include "ghpf/error.hpp"
#include "ghpf/metrics/path_distance.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/plan/planner_session.hpp"
#include "ghpf/potential/setting_potential.hpp"

namespace ghpf {
namespace {

template <class T>
class Session : public ::testing::Test {};
TYPED_TEST_SUITE(Session, testing::BothDimensions);

// Half-metre cells: the path tolerances below are in cells, so a resolution other than 1 checks
// that they are.
template <int D>
Geometry<D> half_metre_cube(int n) {
  return testing::cube<D>(n, 0.5);
}

// Graded P in [0.1, 1] with a few walls: a map where the field has structure everywhere.
template <int D>
Fitness<D> graded_map(int n, std::uint32_t seed) {
  Fitness<D> p(half_metre_cube<D>(n), 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) v = u(rng) < 0.05 ? 0.0 : 0.1 + 0.9 * u(rng);
  return p;
}

template <int D>
Vec<D> centre(const Geometry<D>& g, const Index<D>& c) {
  return g.cell_center(c);
}

// The Hausdorff distance of two paths, in cells.
template <int D>
double hausdorff_cells(const std::vector<Vec<D>>& a, const std::vector<Vec<D>>& b, double h) {
  return hausdorff_distance<D>(a, b) / h;
}

template <int D>
Index<D> random_cell(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> u(0, n - 1);
  Index<D> c{};
  for (int axis = 0; axis < D; ++axis) c[axis] = u(rng);
  return c;
}

// Every cell of the session's map set back to `original` (one update of the whole map).
template <int D>
void restore_map(BasicPlanner<D>& session, const Fitness<D>& original) {
  const Geometry<D>& g = original.geometry();
  std::vector<Index<D>> cells;
  std::vector<double> values;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    cells.push_back(g.cell_of_index(c));
    values.push_back(original.storage()[c]);
  }
  session.update_cells(cells, values);
}

// The session's plan (into `r`), or the code of the error it raised.
template <int D>
std::optional<ErrorCode> plan_or_error(BasicPlanner<D>& session, const BasicPlanResult<D>*& r) {
  try {
    r = &session.plan();
    return std::nullopt;
  } catch (const Error& e) {
    return e.code();
  }
}

// The centre of a random cell with P > 0 in the session's map (an n^D grid).
template <int D>
Vec<D> random_admissible_point(const BasicPlanner<D>& session, std::mt19937& rng, int n) {
  while (true) {
    const Index<D> c = random_cell<D>(rng, n);
    if (session.map()[c] > 0.0) return centre(session.map().geometry(), c);
  }
}

// Compares a session's plan with a fresh ghpf::plan of the same map, start, goal and options:
// the same outcome (or the same error), V to `v_tol`, the same cell roles, the path within 0.1
// cell.
template <int D>
void expect_matches_fresh(BasicPlanner<D>& session, double v_tol, const std::string& where) {
  const Geometry<D>& g = session.map().geometry();
  std::optional<BasicPlanResult<D>> fresh;
  std::optional<ErrorCode> fresh_error;
  try {
    fresh = plan(session.map(), *session.start(), *session.goal(), session.options());
  } catch (const Error& e) {
    fresh_error = e.code();
  }
  const BasicPlanResult<D>* r = nullptr;
  const std::optional<ErrorCode> session_error = plan_or_error(session, r);
  ASSERT_EQ(fresh_error.has_value(), session_error.has_value()) << where;
  if (fresh_error) {
    EXPECT_EQ(*fresh_error, *session_error) << where;
    return;
  }
  ASSERT_EQ(r->potential.state.storage(), fresh->potential.state.storage()) << where;
  double dv = 0.0;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    dv = std::max(dv, std::abs(r->potential.v.storage()[c] - fresh->potential.v.storage()[c]));
  }
  EXPECT_LE(dv, v_tol) << where;
  EXPECT_EQ(r->status, fresh->status) << where;
  EXPECT_LE(hausdorff_cells<D>(r->path.points, fresh->path.points, g.resolution), 0.1) << where;
}

// Plans solved to 1e-12 rather than the default 1e-10: where a path passes near a separatrix
// of V, two fields that both meet 1e-10 (one warm-started, one cold) can steer it a cell apart
// on these small graded maps (0.88 cell measured at 1e-10, 0.0015 cell at 1e-12), which says
// nothing about the session; docs/solver.md has the tolerance study.
PlanOptions tight_options() {
  PlanOptions o;
  o.potential.solver_params.rel_tol = 1e-12;
  return o;
}

struct SessionCase {
  const char* name;
  HpfSetting setting;
  Objective objective;
};

constexpr SessionCase kCases[] = {
    {"neumann", HpfSetting::kNeumann, Objective::kHarmonic},
    {"dirichlet", HpfSetting::kDirichlet, Objective::kHarmonic},
    {"neumann-inflow", HpfSetting::kNeumannInflow, Objective::kHarmonic},
    {"risk", HpfSetting::kNeumann, Objective::kRisk},
};

TYPED_TEST(Session, RandomChangeSequencesMatchFreshPlans) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 40 : 12;
  const int block = D == 2 ? 5 : 3;
  for (const SessionCase& sc : kCases) {
    PlanOptions options = tight_options();
    options.potential.setting = sc.setting;
    options.potential.objective = sc.objective;
    std::mt19937 rng(20 + static_cast<unsigned>(sc.setting) * 7 +
                     static_cast<unsigned>(sc.objective));
    const Fitness<D> original = graded_map<D>(n, 3);
    BasicPlanner<D> session(original, options);
    auto admissible_point = [&]() { return random_admissible_point(session, rng, n); };
    session.set_start(admissible_point());
    session.set_goal(admissible_point());
    std::uniform_int_distribution<int> op(0, 5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int warm = 0;
    int traced_only = 0;
    for (int step = 0; step < 14; ++step) {
      const int kind = step == 0 ? 5 : op(rng);
      std::string what =
          std::string(sc.name) + " step " + std::to_string(step) + " op " + std::to_string(kind);
      if (kind <= 2) {
        // A wall appears (0), a block is restored to the original map (1), P moves (2).
        Index<D> lo = random_cell<D>(rng, n - block);
        Index<D> hi = lo;
        for (int axis = 0; axis < D; ++axis) hi[axis] += block - 1;
        if (kind == 0) session.update_box(lo, hi, 0.0);
        if (kind == 2) session.update_box(lo, hi, 0.1 + 0.9 * u(rng));
        if (kind == 1) {
          std::vector<Index<D>> cells;
          std::vector<double> values;
          Index<D> c = lo;
          for (int k = 0; k < (D == 2 ? block * block : block * block * block); ++k) {
            int rest = k;
            for (int axis = 0; axis < D; ++axis) {
              c[axis] = lo[axis] + rest % block;
              rest /= block;
            }
            cells.push_back(c);
            values.push_back(original[c]);
          }
          session.update_cells(cells, values);
        }
      } else if (kind == 3 || kind == 5) {
        try {
          session.set_start(admissible_point());
        } catch (const Error& e) {
          // Only a start cut off from a still-current goal-rooted field is refused here.
          EXPECT_EQ(e.code(), ErrorCode::kNoPath) << what;
          continue;
        }
      } else {
        try {
          session.set_goal(admissible_point());
        } catch (const Error&) {
          ADD_FAILURE() << what << ": an admissible goal was refused";
        }
      }
      // A wall may have covered the start or the goal, or cut them apart: the session must
      // fail as the fresh plan fails, then plan again once the start has moved.
      expect_matches_fresh(session, 1e-7, what);
      if (session.last_result() && session.report().reuse == SessionReuse::kWarmStart) ++warm;
      if (session.last_result() && session.report().reuse == SessionReuse::kField) ++traced_only;
    }
    const bool warmable =
        sc.objective == Objective::kHarmonic &&
        (sc.setting == HpfSetting::kNeumann || sc.setting == HpfSetting::kDirichlet);
    if (warmable) {
      EXPECT_GT(warm, 0) << sc.name;
    }
    if (sc.setting != HpfSetting::kNeumann || sc.objective == Objective::kRisk) {
      EXPECT_GT(traced_only, 0) << sc.name;
    }
  }
}

// The session keeps its conductivity, faces and operator between plans and updates the cells a
// change touched. Its field must be the same bits as the solve it replaces: solve_potential /
// solve_goal_potential of the same map, warm-started from the session's last V, clamped to
// [0, 1] (and the path
// the same points as a trace of that field), after walls appear and vanish (the roles found
// again), P moves between positive values (rows updated in place), the start and the goal move,
// with gamma and a floor too.
TYPED_TEST(Session, KeptSystemIsTheWarmStartedSolveBitForBit) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 36 : 11;
  const int block = D == 2 ? 5 : 3;
  struct Variant {
    HpfSetting setting;
    double gamma;
    double floor;
  };
  int stood = 0;  // plans that updated rows and whose V came out the same bits (0 iterations)
  for (const Variant var :
       {Variant{HpfSetting::kDirichlet, 1.0, 0.0}, Variant{HpfSetting::kNeumann, 1.0, 0.0},
        Variant{HpfSetting::kDirichlet, 2.0, 0.0}, Variant{HpfSetting::kNeumann, 1.5, 0.0},
        Variant{HpfSetting::kDirichlet, 1.0, 0.02}}) {
    PlanOptions options;
    options.potential.setting = var.setting;
    options.potential.gamma = var.gamma;
    options.potential.floor = var.floor;
    options.potential.solver_params.threads = 1;
    const std::string name = std::string(hpf_setting_name(var.setting)) + " gamma " +
                             std::to_string(var.gamma) + " floor " + std::to_string(var.floor);
    std::mt19937 rng(41 + static_cast<unsigned>(var.gamma * 10) +
                     static_cast<unsigned>(var.setting));
    const Fitness<D> original = graded_map<D>(n, 9);
    BasicPlanner<D> session(original, options);
    const Geometry<D>& g = session.map().geometry();
    auto admissible_point = [&]() { return random_admissible_point(session, rng, n); };
    session.set_start(admissible_point());
    session.set_goal(admissible_point());
    std::uniform_int_distribution<int> op(0, 9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int in_place = 0;  // plans that updated rows without finding the roles again
    for (int step = 0; step < 24; ++step) {
      const int kind = step == 0 ? 9 : op(rng);
      const std::string what =
          name + " step " + std::to_string(step) + " op " + std::to_string(kind);
      Index<D> lo = random_cell<D>(rng, n - block);
      Index<D> hi = lo;
      for (int axis = 0; axis < D; ++axis) hi[axis] += block - 1;
      if (kind == 0) session.update_box(lo, hi, 0.0);
      if (kind >= 1 && kind <= 5) session.update_box(lo, hi, 0.1 + 0.9 * u(rng));
      if (kind == 6) {
        // One cell, barely: the last V still meets the tolerance, no iteration runs, and V
        // (clamped to [0, 1] once already) comes out the same bits: the path stands.
        for (int k = 0; k < 2; ++k) {
          const Index<D> c = random_cell<D>(rng, n);
          session.update_box(c, c, session.map()[c] * (1.0 - 1e-13));
        }
      }
      if (kind == 7) {
        try {
          session.set_start(admissible_point());
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::kNoPath) << what;
        }
      }
      if (kind == 8) session.set_goal(admissible_point());
      if (kind == 9) {
        // Back to the original map: every wall gone, P as it was.
        restore_map(session, original);
      }
      const std::optional<BasicPlanResult<D>> before = session.last_result();
      const Index<D> start_cell = *g.cell_at(*session.start());
      const Index<D> goal_cell = *g.cell_at(*session.goal());
      const Field<double, D>* warm = before ? &before->potential.v : nullptr;
      std::optional<BasicPotential<D>> ref;
      std::optional<ErrorCode> ref_error;
      try {
        ref =
            var.setting == HpfSetting::kNeumann
                ? solve_potential(session.map(), start_cell, goal_cell, options.potential, {}, warm)
                : solve_goal_potential(session.map(), goal_cell, options.potential, {}, warm);
        if (var.setting != HpfSetting::kNeumann) {
          (void)check_path_start(*ref, *session.start(), "start");
        }
        // After a warm start the session clamps V to [0, 1] (as its next warm start would).
        if (ref && warm != nullptr) {
          for (std::size_t c = 0; c < g.cell_count(); ++c) {
            if (ref->state.storage()[c] != CellState::kActive) continue;
            double& v = ref->v.storage()[c];
            v = std::clamp(v, 0.0, 1.0);
          }
        }
      } catch (const Error& e) {
        ref_error = e.code();
        ref.reset();
      }
      const BasicPlanResult<D>* r = nullptr;
      const std::optional<ErrorCode> session_error = plan_or_error(session, r);
      ASSERT_EQ(ref_error.has_value(), session_error.has_value()) << what;
      if (ref_error) {
        EXPECT_EQ(*ref_error, *session_error) << what;
        // Undo the change that failed (a wall over the start or the goal, or between them).
        restore_map(session, original);
        continue;
      }
      if (session.report().reuse == SessionReuse::kResult ||
          session.report().reuse == SessionReuse::kField) {
        continue;  // no solve: the field tests above cover these
      }
      ASSERT_EQ(r->potential.state.storage(), ref->state.storage()) << what;
      ASSERT_EQ(r->potential.v.storage(), ref->v.storage()) << what;
      EXPECT_EQ(r->potential.unknowns, ref->unknowns) << what;
      EXPECT_EQ(r->potential.excluded_cells, ref->excluded_cells) << what;
      EXPECT_EQ(r->potential.forbidden_cells, ref->forbidden_cells) << what;
      EXPECT_EQ(r->potential.report.iterations, ref->report.iterations) << what;
      EXPECT_EQ(r->potential.report.initial_residual, ref->report.initial_residual) << what;
      EXPECT_EQ(r->potential.report.final_residual, ref->report.final_residual) << what;
      if constexpr (D == 2) {
        EXPECT_EQ(r->potential.faces.east, ref->faces.east) << what;
        EXPECT_EQ(r->potential.faces.north, ref->faces.north) << what;
      }
      const Policy<D> policy(*ref);
      BasicPathTracer<D> tracer(*ref, policy, options.trace);
      EXPECT_EQ(r->path.points, tracer.trace(*session.start(), *session.goal()).points) << what;
      const bool changed_only = kind <= 6 && step > 0;
      if (changed_only && before &&
          r->potential.state.storage() == before->potential.state.storage()) {
        ++in_place;
        if (r->potential.v.storage() == before->potential.v.storage()) ++stood;
      }
    }
    EXPECT_GT(in_place, 0) << name;
  }
  EXPECT_GT(stood, 0);
}

// A wall that closes a ring cuts the cells inside it off from the goal: they must be excluded,
// as a fresh plan finds them, and active again when the ring opens.
TYPED_TEST(Session, KeptSystemFindsCutOffRegions) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 24 : 10;
  for (const HpfSetting setting : {HpfSetting::kDirichlet, HpfSetting::kNeumann}) {
    PlanOptions options = tight_options();
    options.potential.setting = setting;
    // Graded P with no walls (a uniform map's paths sit on its symmetry lines, where any
    // rounding moves them).
    Fitness<D> map(half_metre_cube<D>(n), 1.0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.2, 1.0);
    for (double& v : map.storage()) v = u(rng);
    BasicPlanner<D> session(map, options);
    const Geometry<D>& g = map.geometry();
    Index<D> a{}, b{};
    for (int axis = 0; axis < D; ++axis) {
      a[axis] = 1;
      b[axis] = n - 2;
    }
    session.set_start(centre(g, a));
    session.set_goal(centre(g, b));
    session.plan();
    const std::size_t excluded_before = session.last_result()->potential.excluded_cells;
    // The shell of the box 6..10 (6..8 in 3D) around a pocket: every cell of the box with a
    // coordinate on its boundary.
    const int lo = n / 4;
    const int hi = lo + (D == 2 ? 4 : 2);
    std::vector<Index<D>> shell;
    Index<D> c{};
    for (std::size_t k = 0; k < g.cell_count(); ++k) {
      c = g.cell_of_index(k);
      bool inside = true;
      bool on_face = false;
      for (int axis = 0; axis < D; ++axis) {
        inside = inside && c[axis] >= lo && c[axis] <= hi;
        on_face = on_face || c[axis] == lo || c[axis] == hi;
      }
      if (inside && on_face) shell.push_back(c);
    }
    // All of the shell but the middle of one side first (still connected through that face),
    // then that cell (cut off).
    Index<D> gap{};
    for (int axis = 0; axis < D; ++axis) gap[axis] = (lo + hi) / 2;
    gap[0] = lo;
    std::erase(shell, gap);
    shell.push_back(gap);
    std::vector<double> zeros(shell.size() - 1, 0.0);
    session.update_cells(std::span<const Index<D>>(shell.data(), shell.size() - 1), zeros);
    expect_matches_fresh(session, 1e-7, "ring open");
    EXPECT_EQ(session.last_result()->potential.excluded_cells, excluded_before);
    session.update_cells(std::vector<Index<D>>{shell.back()}, std::vector<double>{0.0});
    expect_matches_fresh(session, 1e-7, "ring closed");
    std::size_t pocket = 1;
    for (int axis = 0; axis < D; ++axis) pocket *= static_cast<std::size_t>(hi - lo - 1);
    EXPECT_EQ(session.last_result()->potential.excluded_cells, excluded_before + pocket);
    Index<D> mid{};
    for (int axis = 0; axis < D; ++axis) mid[axis] = (lo + hi) / 2;
    EXPECT_EQ(session.last_result()->potential.state[mid], CellState::kExcluded);
    // P inside the pocket moves: the roles stand (no wall crossed 0), the pocket stays out.
    session.update_cells(std::vector<Index<D>>{mid}, std::vector<double>{0.3});
    expect_matches_fresh(session, 1e-7, "pocket P");
    EXPECT_EQ(session.last_result()->potential.state[mid], CellState::kExcluded);
    // The ring opens again.
    session.update_cells(std::vector<Index<D>>{shell.back()}, std::vector<double>{0.8});
    expect_matches_fresh(session, 1e-7, "ring reopened");
    EXPECT_EQ(session.last_result()->potential.excluded_cells, excluded_before);
  }
}

TYPED_TEST(Session, ReusesWhatTheChangesLeftValid) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 32 : 10;
  const Fitness<D> p = graded_map<D>(n, 5);
  auto free_cell = [&](int value) {
    Index<D> c{};
    for (int axis = 0; axis < D; ++axis) c[axis] = value;
    return c;
  };
  Fitness<D> map = p;
  map[free_cell(1)] = map[free_cell(n - 2)] = map[free_cell(2)] = 1.0;
  const Geometry<D>& g = map.geometry();
  PlanOptions dirichlet = tight_options();
  dirichlet.potential.setting = HpfSetting::kDirichlet;
  BasicPlanner<D> session(map, dirichlet);
  session.set_start(centre(g, free_cell(1)));
  session.set_goal(centre(g, free_cell(n - 2)));
  const BasicPlanResult<D> first = session.plan();
  EXPECT_EQ(session.report().reuse, SessionReuse::kNothing);
  EXPECT_GT(session.report().iterations, 0);
  session.plan();
  EXPECT_EQ(session.report().reuse, SessionReuse::kResult);
  // A new start in a goal-rooted field: the same field, a new trace, bit for bit a fresh plan.
  session.set_start(centre(g, free_cell(2)));
  const BasicPlanResult<D>& moved = session.plan();
  EXPECT_EQ(session.report().reuse, SessionReuse::kField);
  EXPECT_EQ(session.report().iterations, 0);
  EXPECT_EQ(moved.potential.v.storage(), first.potential.v.storage());
  const BasicPlanResult<D> fresh =
      plan(map, centre(g, free_cell(2)), centre(g, free_cell(n - 2)), dirichlet);
  ASSERT_EQ(moved.path.points.size(), fresh.path.points.size());
  for (std::size_t k = 0; k < fresh.path.points.size(); ++k) {
    EXPECT_EQ(moved.path.points[k], fresh.path.points[k]) << k;
  }
  // A map change: a warm-started solve, which needs fewer iterations than the cold one.
  Index<D> c = free_cell(n / 2);
  const double old = session.map()[c];
  session.update_cells(std::vector<Index<D>>{c}, std::vector<double>{old * 0.5});
  session.plan();
  EXPECT_EQ(session.report().reuse, SessionReuse::kWarmStart);
  EXPECT_EQ(session.report().changed_cells, 1u);
  EXPECT_LT(session.report().iterations, first.potential.report.iterations);
  // A moved session keeps its field; its policy is rebuilt for the field's new address.
  BasicPlanner<D> moved_session = std::move(session);
  moved_session.set_start(centre(g, free_cell(1)));
  const BasicPlanResult<D>& again = moved_session.plan();
  EXPECT_EQ(moved_session.report().reuse, SessionReuse::kField);
  const BasicPlanResult<D> fresh_again =
      plan(moved_session.map(), centre(g, free_cell(1)), centre(g, free_cell(n - 2)), dirichlet);
  EXPECT_LE(hausdorff_cells<D>(again.path.points, fresh_again.path.points, g.resolution), 0.1);
  // In the neumann setting the start is the source: moving it is a warm-started solve.
  BasicPlanner<D> neumann(map, tight_options());
  neumann.set_start(centre(g, free_cell(1)));
  neumann.set_goal(centre(g, free_cell(n - 2)));
  neumann.plan();
  neumann.set_start(centre(g, free_cell(2)));
  neumann.plan();
  EXPECT_EQ(neumann.report().reuse, SessionReuse::kWarmStart);
}

TYPED_TEST(Session, BadCallsChangeNothing) {
  constexpr int D = TypeParam::value;
  const int n = D == 2 ? 24 : 8;
  Fitness<D> map(half_metre_cube<D>(n), 1.0);
  Index<D> wall_lo{}, wall_hi{};
  for (int axis = 0; axis < D; ++axis) {
    wall_lo[axis] = 0;
    wall_hi[axis] = n - 1;
  }
  wall_lo[0] = wall_hi[0] = n / 2;  // a wall across the grid at x = n / 2
  Index<D> a{}, b{}, c{};
  for (int axis = 0; axis < D; ++axis) a[axis] = b[axis] = c[axis] = 1;
  b[0] = n / 2 - 2;
  c[0] = n - 2;
  const Geometry<D>& g = map.geometry();
  PlanOptions options = tight_options();
  options.potential.setting = HpfSetting::kDirichlet;
  BasicPlanner<D> session(map, options);
  EXPECT_THROW(session.plan(), Error);  // no start, no goal yet
  session.set_start(centre(g, a));
  session.set_goal(centre(g, b));
  const BasicPlanResult<D> good = session.plan();
  auto expect_code = [](auto&& call, ErrorCode code) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
    }
  };
  Index<D> outside = a;
  outside[0] = n;
  // Outside the grid, NaN, negative or above 1, a mismatched call: the map is as it was.
  expect_code(
      [&] {
        session.update_cells(std::vector<Index<D>>{a, outside}, std::vector<double>{0.5, 0.5});
      },
      ErrorCode::kInvalidProblem);
  expect_code(
      [&] { session.update_cells(std::vector<Index<D>>{c}, std::vector<double>{std::nan("")}); },
      ErrorCode::kInvalidMap);
  expect_code([&] { session.update_box(a, c, -0.5); }, ErrorCode::kInvalidMap);
  expect_code([&] { session.update_box(a, c, 1.5); }, ErrorCode::kInvalidMap);
  expect_code([&] { session.update_box(c, a, 0.5); }, ErrorCode::kUsage);
  expect_code([&] { session.update_cells(std::vector<Index<D>>{a}, std::vector<double>{}); },
              ErrorCode::kUsage);
  EXPECT_EQ(session.map().storage(), map.storage());
  // A start outside, or in a forbidden cell: the start is as it was.
  Vec<D> far = centre(g, a);
  far[0] = -1.0;
  expect_code([&] { session.set_start(far); }, ErrorCode::kInvalidProblem);
  session.update_box(wall_lo, wall_hi, 0.0);
  Index<D> in_wall = a;
  in_wall[0] = n / 2;
  expect_code([&] { session.set_start(centre(g, in_wall)); }, ErrorCode::kInvalidProblem);
  expect_code([&] { session.set_goal(centre(g, in_wall)); }, ErrorCode::kInvalidProblem);
  EXPECT_EQ(*session.start(), centre(g, a));
  // The wall leaves start and goal on one side: the plan is a fresh plan's.
  expect_matches_fresh(session, 1e-7, "walled");
  // A start beyond the wall is cut off from the goal; the current goal-rooted field knows it
  // at once, and the session keeps its start and result.
  expect_code([&] { session.set_start(centre(g, c)); }, ErrorCode::kNoPath);
  EXPECT_EQ(*session.start(), centre(g, a));
  EXPECT_EQ(session.plan().path.points, session.last_result()->path.points);
  EXPECT_EQ(session.report().reuse, SessionReuse::kResult);
  // A goal beyond the wall: the plan fails as a fresh one does (no path) and the session keeps
  // its last result; moving the goal back makes it plan again.
  session.set_goal(centre(g, c));
  expect_code([&] { session.plan(); }, ErrorCode::kNoPath);
  ASSERT_TRUE(session.last_result().has_value());
  session.set_goal(centre(g, b));
  expect_matches_fresh(session, 1e-7, "goal back");
  (void)good;
}

TEST(SessionOptions, RefusedAtConstruction) {
  const Fitness<2> map(half_metre_cube<2>(8), 1.0);
  PlanOptions bad_gamma;
  bad_gamma.potential.gamma = 0.5;
  EXPECT_THROW((Planner{map, bad_gamma}), Error);
  PlanOptions bad_solver;
  bad_solver.potential.solver = "no-such-solver";
  EXPECT_THROW((Planner{map, bad_solver}), Error);
  PlanOptions biharmonic;
  biharmonic.potential.setting = HpfSetting::kBiharmonic;
  EXPECT_NO_THROW((Planner{map, biharmonic}));
  EXPECT_THROW((VolumePlanner{Fitness<3>(half_metre_cube<3>(4), 1.0), biharmonic}), Error);
  Fitness<2> nan_map = map;
  nan_map.storage()[3] = std::nan("");
  EXPECT_THROW(Planner{nan_map}, Error);
}

}  // namespace
}  // namespace ghpf
