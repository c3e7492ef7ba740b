// SPDX-License-Identifier: Apache-2.0
#include "ghpf/plan/planner_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "ghpf/elapsed.hpp"
#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/potential/screened_potential.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "potential/potential_detail.hpp"

namespace ghpf {

namespace {

using ghpf::detail::seconds_since;

// Error(kInvalidProblem) for a cell outside the grid, naming it.
template <int D>
void check_inside(const Geometry<D>& g, const Index<D>& c, const char* what) {
  if (g.contains(c)) return;
  std::ostringstream msg;
  msg << what << " " << kCellWord<D> << " " << index_text(c) << " is outside the "
      << kGridWord<D> << " (" << g.nx << " x " << g.ny;
  if constexpr (D == 3) msg << " x " << g.nz;
  msg << " " << kCellWord<D> << "s)";
  throw Error(ErrorCode::kInvalidProblem, msg.str());
}

// Error(kInvalidMap) unless v is a fitness (finite, in [0, 1]), naming the cell.
template <int D>
void check_value(double v, const Index<D>& c) {
  if (std::isfinite(v) && v >= 0.0 && v <= 1.0) return;
  std::ostringstream msg;
  msg << "update: P = " << v << " at " << kCellWord<D> << " " << index_text(c)
      << " is not a fitness (finite, in [0, 1])";
  throw Error(ErrorCode::kInvalidMap, msg.str());
}

// Above this many cells a session keeps no system between plans: it would hold about 65 bytes a
// cell (81 a voxel) beside the field, over a gigabyte.
constexpr std::size_t kMaxKeptCells = std::size_t{1} << 24;

}  // namespace

// What solve_kept keeps between plans: the conductivity and its faces (updated where cells
// changed), the assembled operator with its right-hand side (rows updated where the roles stand,
// assembled again where they do not), and the solver's vector (the old V's buffer, reused).
template <int D>
struct BasicPlanner<D>::Kept {
  Fitness<D> sigma;
  FaceConductances faces;
  AssembledSystem sys;
  std::vector<double> x;
};

std::string_view session_reuse_name(SessionReuse reuse) {
  switch (reuse) {
    case SessionReuse::kNothing:
      return "nothing";
    case SessionReuse::kWarmStart:
      return "warm_start";
    case SessionReuse::kField:
      return "field";
    case SessionReuse::kResult:
      return "result";
  }
  return "unknown";
}

template <int D>
BasicPlanner<D>::BasicPlanner(Fitness<D> p, PlanOptions options)
    : p_(std::move(p)), options_(std::move(options)) {
  validate_fitness(p_);
  check_trace_options(options_.trace);
  if (options_.trace.fan != 0) {
    // The session keeps one tracer and its descent tree for the start's streamline.
    throw Error(ErrorCode::kUsage,
                "the planner session traces the start's streamline: fan must "
                "be 0 (the fan is plan()'s)");
  }
  // The options a plan would refuse are refused here, before the first plan: conductivity
  // checks gamma and floor on a one-cell map, make_solver the solver's name.
  Geometry<D> g = p_.geometry();
  g.nx = g.ny = 1;
  if constexpr (D == 3) g.nz = 1;
  (void)conductivity(Fitness<D>(g, 1.0), options_.potential.gamma, options_.potential.floor);
  if (options_.potential.objective == Objective::kRisk) check_risk_options(options_.potential);
  if (D == 3 && options_.potential.setting == HpfSetting::kBiharmonic) {
    throw Error(ErrorCode::kUsage,
                "the biharmonic setting plans on 2D maps only; in a volume choose neumann, "
                "neumann-inflow or dirichlet");
  }
  (void)make_solver(options_.potential.solver);
}

template <int D>
BasicPlanner<D>::~BasicPlanner() = default;
// The policy and tracer point into result_, whose address a move changes: the moved-to session
// builds them again on its next trace.
template <int D>
BasicPlanner<D>::BasicPlanner(BasicPlanner&& other) noexcept {
  *this = std::move(other);
}
template <int D>
BasicPlanner<D>& BasicPlanner<D>::operator=(BasicPlanner&& other) noexcept {
  if (this == &other) return *this;
  p_ = std::move(other.p_);
  options_ = std::move(other.options_);
  start_ = other.start_;
  goal_ = other.goal_;
  result_ = std::move(other.result_);
  report_ = other.report_;
  kept_ = std::move(other.kept_);
  changed_ = std::move(other.changed_);
  changed_cells_ = other.changed_cells_;
  start_moved_ = other.start_moved_;
  goal_moved_ = other.goal_moved_;
  policy_.reset();
  tracer_.reset();
  other.policy_.reset();
  other.tracer_.reset();
  other.result_.reset();
  return *this;
}

template <int D>
bool BasicPlanner<D>::field_needs_start() const {
  return options_.potential.setting == HpfSetting::kNeumann &&
         options_.potential.objective == Objective::kHarmonic;
}

template <int D>
bool BasicPlanner<D>::keeps_system() const {
  const PotentialOptions& o = options_.potential;
  return o.objective == Objective::kHarmonic &&
         (o.setting == HpfSetting::kNeumann || o.setting == HpfSetting::kDirichlet) &&
         p_.size() <= kMaxKeptCells;
}

template <int D>
Index<D> BasicPlanner<D>::checked_endpoint(const Vec<D>& point, const char* what) const {
  const Index<D> c = locate(p_.geometry(), point, what);
  // The conductivity is 0 exactly where P = 0 and there is no floor (gamma keeps P > 0 > 0).
  if (p_[c] == 0.0 && options_.potential.floor == 0.0) {
    std::ostringstream msg;
    msg << what << " " << kCellWord<D> << " " << index_text(c) << " is forbidden (P = 0)";
    throw Error(ErrorCode::kInvalidProblem, msg.str());
  }
  return c;
}

template <int D>
void BasicPlanner<D>::set_start(const Vec<D>& start) {
  (void)checked_endpoint(start, "start");
  // In a goal-rooted field that is still current, a start cut off from the goal is known now.
  if (result_ && !field_needs_start() && changed_cells_ == 0 && !goal_moved_) {
    (void)check_path_start(result_->potential, start, "start");
  }
  if (start_ && *start_ == start) return;
  start_ = start;
  start_moved_ = true;
}

template <int D>
void BasicPlanner<D>::set_goal(const Vec<D>& goal) {
  (void)checked_endpoint(goal, "goal");
  if (goal_ && *goal_ == goal) return;
  goal_ = goal;
  goal_moved_ = true;
}

template <int D>
void BasicPlanner<D>::update_cells(std::span<const std::type_identity_t<Index<D>>> cells,
                                   std::span<const double> values) {
  if (cells.size() != values.size()) {
    throw Error(ErrorCode::kUsage, "update: " + std::to_string(cells.size()) + " " + kCellWord<D> +
                                       "s but " + std::to_string(values.size()) + " values");
  }
  // Everything is checked before anything changes: a bad entry leaves the map as it was.
  for (std::size_t k = 0; k < cells.size(); ++k) {
    check_inside(p_.geometry(), cells[k], "update:");
    check_value(values[k], cells[k]);
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    double& v = p_[cells[k]];
    if (v == values[k]) continue;
    v = values[k];
    ++changed_cells_;
    note_change(p_.geometry().index(cells[k]));
  }
}

template <int D>
void BasicPlanner<D>::update_box(const Index<D>& lo, const Index<D>& hi, double value) {
  check_inside(p_.geometry(), lo, "update: box corner");
  check_inside(p_.geometry(), hi, "update: box corner");
  check_value(value, lo);
  for (int axis = 0; axis < D; ++axis) {
    if (lo[axis] > hi[axis]) {
      throw Error(ErrorCode::kUsage, "update: empty box " + index_text(lo) + " .. " +
                                         index_text(hi) + " (each lower index <= its upper)");
    }
  }
  Index<D> c = lo;
  // Odometer over the box, x fastest (the memory order).
  while (true) {
    double& v = p_[c];
    if (v != value) {
      v = value;
      ++changed_cells_;
      note_change(p_.geometry().index(c));
    }
    int axis = 0;
    while (axis < D && c[axis] == hi[axis]) {
      c[axis] = lo[axis];
      ++axis;
    }
    if (axis == D) break;
    ++c[axis];
  }
}

template <int D>
BasicPotential<D> BasicPlanner<D>::solve(const Vec<D>& start, const Vec<D>& goal,
                                         const SolveControl& control, SessionReuse& reuse) const {
  const PotentialOptions& o = options_.potential;
  const Index<D> goal_cell = locate(p_.geometry(), goal, "goal");
  // The harmonic second-order problems whose V lies in [0, 1] start from the last V: neumann
  // (eq. 10) and dirichlet. neumann-inflow's V is rescaled after its solve, the biharmonic and
  // risk fields have solvers of their own, so those start cold.
  const bool warmable = result_ && o.objective == Objective::kHarmonic &&
                        (o.setting == HpfSetting::kNeumann || o.setting == HpfSetting::kDirichlet);
  const Field<double, D>* warm = warmable ? &result_->potential.v : nullptr;
  reuse = warm != nullptr ? SessionReuse::kWarmStart : SessionReuse::kNothing;
  if (field_needs_start()) {
    return solve_potential(p_, locate(p_.geometry(), start, "start"), goal_cell, o, control, warm);
  }
  return solve_goal_potential(p_, goal_cell, o, control, warm);
}

template <int D>
void BasicPlanner<D>::note_change(std::size_t cell) {
  if (!kept_) return;
  // Past an eighth of the map, updating cell by cell costs more than building anew.
  if (changed_.size() >= p_.size() / 8) {
    kept_.reset();
    changed_.clear();
    return;
  }
  changed_.push_back(cell);
}

template <int D>
bool BasicPlanner<D>::solve_kept(const Vec<D>& start, const Vec<D>& goal,
                                 const SolveControl& control, SessionReport& rep) {
  const PotentialOptions& o = options_.potential;
  const Geometry<D>& g = p_.geometry();
  const std::size_t n = g.cell_count();
  const bool dirichlet = o.setting == HpfSetting::kDirichlet;
  const Index<D> goal_cell = locate(g, goal, "goal");
  BasicPotential<D>* last = result_ ? &result_->potential : nullptr;
  rep.reuse = last != nullptr ? SessionReuse::kWarmStart : SessionReuse::kNothing;
  // The roles are found again only when they can have changed: a new goal, a new neumann
  // source, or a cell whose conductivity crossed 0 (a wall appeared or went; connectivity may
  // have changed anywhere). A P that moved between positive values leaves every role as it was.
  bool reclassify = last == nullptr || goal_moved_ || (field_needs_start() && start_moved_);
  const bool fresh = !kept_;
  if (fresh) {
    kept_ = std::make_unique<Kept>();
    kept_->sigma = conductivity(p_, o.gamma, o.floor);
    kept_->faces = face_conductances(kept_->sigma);
    reclassify = true;
  } else {
    std::vector<double>& sigma = kept_->sigma.storage();
    for (const std::size_t c : changed_) {
      const double s = detail::conductivity_of(p_.storage()[c], o.gamma, o.floor);
      reclassify = reclassify || ((s > 0.0) != (sigma[c] > 0.0));
      sigma[c] = s;
    }
    detail::update_faces(kept_->sigma, std::span<const std::size_t>(changed_), kept_->faces);
  }
  Kept& k = *kept_;
  // The new roles, when found again (the last result's stand otherwise): built beside the last
  // result, which stays whole until nothing can throw any more.
  BasicPotential<D> next;
  if (reclassify) {
    if (dirichlet) {
      detail::check_endpoint(k.sigma, goal_cell, "goal");
      for (int axis = 0; axis < D; ++axis) next.start[axis] = -1;
      next.goal = goal_cell;
      next.setting = o.setting;
      detail::classify_towards_goal(k.sigma, k.faces, next);
    } else {
      classify_cells(k.sigma, locate(g, start, "start"), goal_cell, next);
    }
    k.sys = assemble_system(k.faces, next.state);
    if (dirichlet) detail::add_dirichlet_walls(k.sigma, next.state, k.sys);
  } else {
    // The rows that hear of a changed cell: its own and its 2 D neighbours'.
    std::vector<std::size_t> rows;
    rows.reserve(changed_.size() * (2 * D + 1));
    for (const std::size_t c : changed_) {
      rows.push_back(c);
      const Index<D> cell = g.cell_of_index(c);
      for (int axis = 0; axis < D; ++axis) {
        if (cell[axis] > 0) rows.push_back(c - g.stride(axis));
        if (cell[axis] + 1 < g.extent(axis)) rows.push_back(c + g.stride(axis));
      }
    }
    detail::reassemble_rows(k.sigma, k.faces, last->state, dirichlet,
                            std::span<const std::size_t>(rows), k.sys);
  }
  const Field<CellState, D>& state = reclassify ? next.state : last->state;
  // The initial guess of solve_goal_potential and solve_potential: the last V clamped to
  // [0, 1] on the unknowns, 0 elsewhere.
  std::vector<double>& x = k.x;
  x.assign(n, 0.0);
  if (last != nullptr) {
    const std::vector<double>& warm = last->v.storage();
    for (std::size_t c = 0; c < n; ++c) {
      if (k.sys.system.unknown[c]) x[c] = std::clamp(warm[c], 0.0, 1.0);
    }
  }
  const SolveReport report =
      make_solver(o.solver)->solve(k.sys.system, k.sys.rhs, x, o.solver_params, control);
  detail::require_converged(report, o);
  // V as those functions write it: the unknowns' values, 0 at the sink, 1 at the source and in
  // forbidden and excluded cells. After a warm start the unknowns are also clamped to [0, 1]
  // (where the exact V lies: the maximum principle), as the next warm start would clamp them:
  // otherwise the rounding above 1 that a solve leaves in the flat far field (1e-11 on 1000^2
  // dirichlet) is clamped away by the next plan, which changes V although no iteration ran,
  // and the policy, tracer and descent tree (0.3 s on 1000^2) are built again for nothing. A
  // cold solve is left as it is: the first plan is a fresh plan's, bit for bit.
  const std::vector<CellState>& roles = state.storage();
  const bool clamp = last != nullptr;
  for (std::size_t c = 0; c < n; ++c) {
    if (roles[c] != CellState::kActive) {
      x[c] = roles[c] == CellState::kSink ? 0.0 : 1.0;
    } else if (clamp) {
      x[c] = std::clamp(x[c], 0.0, 1.0);
    }
  }
  if (reclassify) {
    next.v = Field<double, D>(g, std::move(x));
    // The one error left (a start cut off from the goal) is raised before anything is replaced.
    if (!field_needs_start()) check_path_start(next, start, "start");
  } else if (!field_needs_start()) {
    check_path_start(*last, start, "start");
  }
  // Nothing throws from here on.
  if (last == nullptr) {
    if constexpr (D == 2) next.faces = k.faces;
    next.report = report;
    result_.emplace();
    result_->potential = std::move(next);
    k.x.clear();
    return false;
  }
  const std::vector<double>& new_v = reclassify ? next.v.storage() : x;
  const bool stands =
      new_v == last->v.storage() && (!reclassify || next.state.storage() == last->state.storage());
  if (reclassify) {
    next.v.storage().swap(last->v.storage());
    k.x = std::move(next.v.storage());  // the old V's buffer, for the next solve
    last->state = std::move(next.state);
    last->start = next.start;
    last->goal = next.goal;
    last->forbidden_cells = next.forbidden_cells;
    last->excluded_cells = next.excluded_cells;
    last->unknowns = next.unknowns;
  } else if (!stands) {
    x.swap(last->v.storage());
  }
  if constexpr (D == 2) {
    if (fresh) {
      last->faces = k.faces;
    } else {
      detail::update_faces(k.sigma, std::span<const std::size_t>(changed_), last->faces);
    }
  }
  last->report = report;
  return stands;
}

template <int D>
const BasicPlanResult<D>& BasicPlanner<D>::plan(const SolveControl& control) {
  if (!start_ || !goal_) {
    throw Error(ErrorCode::kUsage, "plan: set the start and the goal first");
  }
  const auto t0 = std::chrono::steady_clock::now();
  SessionReport rep;
  rep.changed_cells = changed_cells_;
  const bool field_current =
      result_ && changed_cells_ == 0 && !goal_moved_ && !(start_moved_ && field_needs_start());
  if (field_current && !start_moved_) {
    rep.reuse = SessionReuse::kResult;
    report_ = rep;
    return *result_;
  }
  const Vec<D> start = *start_;
  const Vec<D> goal = *goal_;
  // As ghpf::plan traces: from the source, or checked and traced as one of plan_starts'
  // starts in a goal-rooted field. The tracer's descent tree is a function of the field alone,
  // so a tracer kept from an earlier trace gives the path a fresh one gives.
  auto trace = [&](const BasicPotential<D>& potential, BasicPlanResult<D>& r) {
    const auto t1 = std::chrono::steady_clock::now();
    if (!tracer_) {
      policy_ = std::make_unique<Policy<D>>(potential);
      tracer_ = std::make_unique<BasicPathTracer<D>>(potential, *policy_, options_.trace);
    }
    r.path = tracer_->trace(start, goal);
    r.metrics = evaluate_path(p_, r.path.points);
    r.status = plan_status(r.path);
    r.times.trace = seconds_since(t1);
  };
  // After a solve (kept system or not): the totals and what the report says of the solve.
  auto report_solve = [&](BasicPlanResult<D>& r) {
    r.times.total = seconds_since(t0);
    rep.iterations = r.potential.report.iterations;
    rep.setup_seconds = r.potential.report.setup_seconds;
    rep.solve_seconds = r.times.solve;
    rep.trace_seconds = r.times.trace;
  };
  if (field_current) {
    // A new start in a goal-rooted field: the field stands, only the path is new. The trace
    // runs before anything is replaced, so a start it refuses leaves the last result whole.
    BasicPlanResult<D> r;
    check_path_start(result_->potential, start, "start");
    trace(result_->potential, r);
    result_->path = std::move(r.path);
    result_->metrics = r.metrics;
    result_->status = r.status;
    result_->times = PlanTimes{0.0, r.times.trace, seconds_since(t0)};
    rep.reuse = SessionReuse::kField;
    rep.trace_seconds = r.times.trace;
  } else if (keeps_system()) {
    bool field_stands = false;
    try {
      field_stands = solve_kept(start, goal, control, rep);
    } catch (...) {
      // The kept system may be half updated: the next plan builds it again from the map.
      kept_.reset();
      changed_.clear();
      throw;
    }
    BasicPlanResult<D>& kept = *result_;
    kept.times.solve = seconds_since(t0);
    if (!field_stands) {
      tracer_.reset();
      policy_.reset();
    }
    if (field_stands && !start_moved_) {
      // The same V, roles, start and goal: the trace, a function of those alone, would give the
      // same path. Only its scores change, with P under it.
      const auto t1 = std::chrono::steady_clock::now();
      kept.metrics = evaluate_path(p_, kept.path.points);
      kept.times.trace = seconds_since(t1);
    } else {
      trace(kept.potential, kept);
    }
    report_solve(kept);
  } else {
    BasicPlanResult<D> r;
    r.potential = solve(start, goal, control, rep.reuse);
    r.times.solve = seconds_since(t0);
    // The one error a trace can raise (a start cut off from the goal) is raised before the new
    // field takes the last result's place; the policy and tracer are then built on it there.
    if (!field_needs_start()) check_path_start(r.potential, start, "start");
    tracer_.reset();
    policy_.reset();
    result_.reset();
    result_.emplace(std::move(r));
    trace(result_->potential, *result_);
    report_solve(*result_);
  }
  changed_cells_ = 0;
  changed_.clear();
  start_moved_ = false;
  goal_moved_ = false;
  report_ = rep;
  return *result_;
}

template class BasicPlanner<2>;
template class BasicPlanner<3>;

}  // namespace ghpf
