// SPDX-License-Identifier: Apache-2.0
#include "ghpf/plan/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/tracer.hpp"

namespace ghpf {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long kMaxSteps = 20'000'000;  // per trial: a guard against a typo in dt or time_limit

template <int D>
bool same_extents(const Geometry<D>& a, const Geometry<D>& b) {
  for (int axis = 0; axis < D; ++axis) {
    if (a.extent(axis) != b.extent(axis)) return false;
  }
  return true;
}

// ---- random stream ----------------------------------------------------------------------------

// splitmix64 (Steele, Lea, Flood 2014): tiny, and the same numbers on every platform, unlike the
// <random> distributions.
std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t& state) {  // in [0, 1)
  return static_cast<double>(splitmix(state) >> 11) * 0x1.0p-53;
}

// The kicks of one trial: marks (metres travelled or seconds) of a Poisson process of the given
// rate, each with a direction. Every agent gets a copy, so all meet the same kicks. Each kick
// draws its mark, then its angle about the vertical; in a volume then its height z = cos(polar)
// uniform in [-1, 1), which makes the direction uniform on the sphere (Archimedes: equal bands
// of z cut equal areas). A map's draws are the ones they always were.
template <int D>
class KickStream {
 public:
  KickStream(std::uint64_t seed, int trial, double rate) : rate_(rate) {
    state_ = seed ^ (0xD1B54A32D192ED03ull * (static_cast<std::uint64_t>(trial) + 1));
    splitmix(state_);
    draw();
  }
  double next_mark() const { return mark_; }
  Vec<D> direction() const {
    if constexpr (D == 2) {
      return {std::cos(angle_), std::sin(angle_)};
    } else {
      const double ring = std::sqrt(std::max(0.0, 1.0 - height_ * height_));
      return {ring * std::cos(angle_), ring * std::sin(angle_), height_};
    }
  }
  void advance() { draw(); }

 private:
  void draw() {
    if (!(rate_ > 0.0)) {
      mark_ = kInf;
      return;
    }
    mark_ += -std::log(1.0 - uniform01(state_)) / rate_;  // exponential gaps
    angle_ = 2.0 * std::numbers::pi * uniform01(state_);
    if constexpr (D == 3) height_ = 1.0 - 2.0 * uniform01(state_);
  }
  double rate_;
  std::uint64_t state_ = 0;
  double mark_ = 0.0;
  double angle_ = 0.0;
  double height_ = 0.0;  // volumes only
};

// ---- the nominal path: arc length, progress along it, deviation from it -----------------------

template <int D>
class PathProgress {
 public:
  explicit PathProgress(std::span<const Vec<D>> points) : points_(points.begin(), points.end()) {
    arc_.assign(points_.size(), 0.0);
    for (std::size_t k = 1; k < points_.size(); ++k) {
      arc_[k] = arc_[k - 1] + norm(points_[k] - points_[k - 1]);
    }
  }
  double length() const { return arc_.back(); }

  // The point at arc length s (clamped to the path).
  Vec<D> at(double s) const {
    if (s <= 0.0) return points_.front();
    if (s >= length()) return points_.back();
    const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
    const std::size_t k = static_cast<std::size_t>(it - arc_.begin());  // arc_[k-1] <= s < arc_[k]
    const double seg = arc_[k] - arc_[k - 1];
    const double f = seg > 0.0 ? (s - arc_[k - 1]) / seg : 0.0;
    return points_[k - 1] + f * (points_[k] - points_[k - 1]);
  }

  // The path's vertices strictly inside (from, to) in arc length, then the point at `to`.
  std::vector<Vec<D>> between(double from, double to) const {
    std::vector<Vec<D>> out;
    auto it = std::upper_bound(arc_.begin(), arc_.end(), from);
    for (; it != arc_.end() && *it < to; ++it) {
      out.push_back(points_[static_cast<std::size_t>(it - arc_.begin())]);
    }
    out.push_back(at(to));
    return out;
  }

  // The nearest point to x among the segments that overlap [from, to] in arc length: its arc
  // length and distance.
  std::pair<double, double> nearest(const Vec<D>& x, double from, double to) const {
    double best_d = kInf;
    double best_s = from;
    if (points_.size() == 1) return {0.0, norm(x - points_[0])};
    auto first = std::upper_bound(arc_.begin(), arc_.end(), std::max(from, 0.0));
    std::size_t k = first == arc_.begin() ? 1 : static_cast<std::size_t>(first - arc_.begin());
    for (; k < points_.size(); ++k) {
      if (arc_[k - 1] > to) break;
      const Vec<D> a = points_[k - 1];
      const Vec<D> d = points_[k] - a;
      const double dd = dot(d, d);
      const double f = dd > 0.0 ? std::clamp(dot(x - a, d) / dd, 0.0, 1.0) : 0.0;
      const double dist = norm(x - (a + f * d));
      if (dist < best_d) {
        best_d = dist;
        best_s = arc_[k - 1] + f * (arc_[k] - arc_[k - 1]);
      }
    }
    return {best_s, best_d};
  }

 private:
  std::vector<Vec<D>> points_;
  std::vector<double> arc_;
};

// ---- one agent through one trial --------------------------------------------------------------

template <int D>
struct Setup {
  const Fitness<D>& p;
  const BasicSimulateOptions<D>& o;
  Vec<D> start, goal;
  double step = 0.0;    // metres per control step, own motion
  double window = 0.0;  // arc length searched ahead of (and behind) the progress point, m
  double dt = 0.0, time_limit = 0.0, goal_radius = 0.0, lookahead = 0.0;
};

template <int D>
bool in_wall(const Fitness<D>& p, const Vec<D>& x) {
  const std::optional<Index<D>> c = p.geometry().cell_at(x);
  return c && !(p[*c] > 0.0);
}

// The agent's own motion over one step: a polyline from its position. nullopt = no command.
template <int D>
class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::optional<std::vector<Vec<D>>> motion(const Vec<D>& x) = 0;
};

// Follows the policy's streamline: the look-ahead trace from x, cut at one step of arc length.
template <int D>
class PolicyController final : public Controller<D> {
 public:
  PolicyController(const BasicPotential<D>& potential, const Policy<D>& policy, const Setup<D>& s)
      : g_(potential.v.geometry()), s_(s), tracer_(potential, policy, look_ahead(s)) {}

  std::optional<std::vector<Vec<D>>> motion(const Vec<D>& x) override {
    const std::optional<Index<D>> c = g_.cell_at(x);
    if (!c) return std::nullopt;
    BasicTracedPath<D> trace;
    try {
      trace = tracer_.trace(x, s_.goal);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::kInvalidProblem) return std::nullopt;  // not admissible: u = 0
      throw;
    }
    std::vector<Vec<D>> out{x};
    double left = s_.step;
    for (std::size_t k = 1; k < trace.points.size() && left > 0.0; ++k) {
      const Vec<D> d = trace.points[k] - out.back();
      const double len = norm(d);
      if (len <= left) {
        out.push_back(trace.points[k]);
        left -= len;
      } else {
        out.push_back(out.back() + (left / len) * d);
        left = 0.0;
      }
    }
    if (out.size() == 1) return std::nullopt;
    return out;
  }

 private:
  static TraceOptions look_ahead(const Setup<D>& s) {
    TraceOptions t;
    // Long enough for the tracer's stall test to see a stall within one look-ahead.
    t.max_length_cells = std::max(t.stall_cells + 2.0, 4.0 * s.step / s.p.geometry().resolution);
    return t;
  }
  Geometry<D> g_;
  const Setup<D>& s_;
  BasicPathTracer<D> tracer_;
};

// Tracks a fixed path without replanning: progress is the nearest path point at most a window
// ahead of the last; the agent heads for the point `lookahead` further along.
template <int D>
class TrackController final : public Controller<D> {
 public:
  TrackController(const PathProgress<D>& path, const Setup<D>& s) : path_(path), s_(s) {}

  std::optional<std::vector<Vec<D>>> motion(const Vec<D>& x) override {
    progress_ = std::max(progress_, path_.nearest(x, progress_, progress_ + s_.window).first);
    // The look-ahead point, pulled back towards the progress point until the agent has a line of
    // sight to it (no P = 0 cell on the way), so that it does not cut a corner it was not
    // pushed into; with no sight even of the progress point it heads there all the same.
    Vec<D> target = path_.at(progress_);
    for (double ahead = s_.lookahead; ahead > 0.0; ahead *= 0.5) {
      const Vec<D> q = path_.at(progress_ + ahead);
      const std::array<Vec<D>, 2> segment{x, q};
      if (evaluate_path(s_.p, segment).min_fitness > 0.0) {
        target = q;
        break;
      }
      if (ahead < 0.125 * s_.step) break;
    }
    const Vec<D> d = target - x;
    const double len = norm(d);
    if (!(len > 0.0)) return std::nullopt;
    return std::vector<Vec<D>>{x, len <= s_.step ? target : x + (s_.step / len) * d};
  }

 private:
  const PathProgress<D>& path_;
  const Setup<D>& s_;
  double progress_ = 0.0;
};

// Executes the path's motion as planned: each step the displacement of the next `step` metres
// of the path, applied where the agent actually is.
template <int D>
class OpenLoopController final : public Controller<D> {
 public:
  OpenLoopController(const PathProgress<D>& path, const Setup<D>& s) : path_(path), s_(s) {}

  std::optional<std::vector<Vec<D>>> motion(const Vec<D>& x) override {
    if (arc_ >= path_.length()) return std::nullopt;  // the plan has run out
    const double next = std::min(arc_ + s_.step, path_.length());
    const Vec<D> from = path_.at(arc_);
    std::vector<Vec<D>> out{x};
    for (const Vec<D>& q : path_.between(arc_, next)) out.push_back(x + (q - from));
    arc_ = next;
    return out;
  }

 private:
  const PathProgress<D>& path_;
  const Setup<D>& s_;
  double arc_ = 0.0;
};

template <int D>
BasicTrialResult<D> run_trial(const Setup<D>& s, Controller<D>& controller,
                              const PathProgress<D>& nominal, KickStream<D> kicks, bool record) {
  const Fitness<D>& p = s.p;
  const Geometry<D>& g = p.geometry();
  BasicTrialResult<D> r;
  Vec<D> x = s.start;
  double progress = 0.0;  // along the nominal path, for the deviation
  double deviation_sum = 0.0;
  long samples = 0;
  if (record) r.trajectory.push_back(x);
  auto end = [&](TrialOutcome outcome) {
    r.outcome = outcome;
    r.mean_deviation = samples > 0 ? deviation_sum / static_cast<double>(samples) : 0.0;
    return r;
  };
  for (long step = 0;; ++step) {
    if (norm(x - s.goal) <= s.goal_radius) return end(TrialOutcome::kReached);
    if (r.time >= s.time_limit || step >= kMaxSteps) return end(TrialOutcome::kTimeOut);
    const bool started_in_wall = in_wall(p, x);
    std::optional<std::vector<Vec<D>>> own = controller.motion(x);
    if (!own) return end(TrialOutcome::kStuck);
    std::vector<Vec<D>>& moved = *own;
    for (std::size_t k = 1; k < moved.size(); ++k) r.travelled += norm(moved[k] - moved[k - 1]);
    if (s.o.drift != nullptr) {
      const Vec<D> v = drift_at(*s.o.drift, x);
      moved.push_back(moved.back() + s.dt * v);
    }
    r.time += s.dt;
    const PathMetrics m = evaluate_path(p, moved);
    r.risk += m.risk;
    x = moved.back();
    if (record) r.trajectory.push_back(x);
    if (!g.cell_at(x)) return end(TrialOutcome::kLeftMap);
    // Soft walls: an agent a kick left in a P = 0 cell may move inside it on its way out.
    const bool may_cross = s.o.walls == WallRule::kSoft && started_in_wall;
    if (m.min_fitness <= 0.0 && !may_cross) return end(TrialOutcome::kCollision);

    const auto [s_near, d_near] =
        nominal.nearest(x, std::max(0.0, progress - s.window), progress + s.window);
    progress = std::max(progress, s_near);
    deviation_sum += d_near;
    ++samples;
    r.max_deviation = std::max(r.max_deviation, d_near);

    const double clock = s.o.kick_rate_unit == KickRateUnit::kPerMetre ? r.travelled : r.time;
    while (kicks.next_mark() <= clock) {
      x = x + s.o.kick_size * kicks.direction();
      kicks.advance();
      ++r.kicks;
      if (record) r.trajectory.push_back(x);
      if (!g.cell_at(x)) return end(TrialOutcome::kLeftMap);
      if (s.o.walls == WallRule::kSolid && in_wall(p, x)) return end(TrialOutcome::kCollision);
    }
  }
}

template <int D>
BasicAgentSummary<D> summarise(std::string name, std::span<const Vec<D>> nominal,
                               std::vector<BasicTrialResult<D>> trials) {
  BasicAgentSummary<D> a;
  a.name = std::move(name);
  a.nominal.assign(nominal.begin(), nominal.end());
  double time = 0.0;
  double risk = 0.0;
  for (const BasicTrialResult<D>& t : trials) {
    ++a.outcome_counts[static_cast<int>(t.outcome)];
    a.mean_deviation += t.mean_deviation;
    a.max_deviation = std::max(a.max_deviation, t.max_deviation);
    if (t.outcome != TrialOutcome::kReached) continue;
    ++a.successes;
    time += t.time;
    risk += t.risk;
  }
  const double n = static_cast<double>(trials.size());
  a.success_rate = a.successes / n;
  a.mean_deviation /= n;
  a.mean_time = a.successes > 0 ? time / a.successes : 0.0;
  a.mean_risk = a.successes > 0 ? risk / a.successes : 0.0;
  a.trials = std::move(trials);
  return a;
}

template <int D>
void check_options(const Fitness<D>& p, const BasicSimulateOptions<D>& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorCode::kUsage, "simulate: " + what); };
  auto finite_non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
  if (o.trials < 1 || o.trials > 1'000'000) bad("trials must lie in [1, 1000000]");
  if (!(o.speed > 0.0) || !std::isfinite(o.speed)) bad("speed must be positive");
  if (!finite_non_negative(o.dt)) bad("dt must be >= 0 (0 = automatic)");
  if (!finite_non_negative(o.kick_size)) bad("kick size must be >= 0");
  if (!finite_non_negative(o.kick_rate)) bad("kick rate must be >= 0");
  if (!finite_non_negative(o.time_limit)) bad("time limit must be >= 0 (0 = automatic)");
  if (!finite_non_negative(o.goal_radius)) bad("goal radius must be >= 0 (0 = one cell)");
  if (!finite_non_negative(o.lookahead)) bad("lookahead must be >= 0 (0 = two cells)");
  if (o.recorded_trials < 0) bad("recorded trials must be >= 0");
  const double h = p.geometry().resolution;
  if (o.dt > 0.0 && o.speed * o.dt > h) {
    std::ostringstream msg;
    msg << "a step of speed x dt = " << o.speed * o.dt << " m is more than a "
        << kCellWord<D> << " (" << h << " m); take a smaller dt";
    bad(msg.str());
  }
  if (o.drift != nullptr) {
    if (!same_extents(p.geometry(), o.drift->geometry())) {
      bad(std::string("the drift grid does not match the ") + kGridWord<D> + " grid");
    }
    validate_drift(*o.drift);
  }
}

}  // namespace

const char* trial_outcome_name(TrialOutcome outcome) noexcept {
  switch (outcome) {
    case TrialOutcome::kReached:
      return "reached";
    case TrialOutcome::kCollision:
      return "collision";
    case TrialOutcome::kLeftMap:
      return "left_map";
    case TrialOutcome::kStuck:
      return "stuck";
    case TrialOutcome::kTimeOut:
      return "time_out";
  }
  return "unknown";
}

template <int D>
BasicSimulationResult<D> simulate(const Fitness<D>& p, const BasicPotential<D>& potential,
                                  const std::type_identity_t<Vec<D>>& start,
                                  const std::type_identity_t<Vec<D>>& goal,
                                  std::span<const std::type_identity_t<Vec<D>>> ghpf_path,
                                  std::span<const std::type_identity_t<BasicReplayPath<D>>> replays,
                                  const std::type_identity_t<BasicSimulateOptions<D>>& o,
                                  const SolveControl& control) {
  check_options(p, o);
  if (ghpf_path.empty())
    throw Error(ErrorCode::kInvalidProblem, "simulate: the GHPF path is empty");
  for (const BasicReplayPath<D>& r : replays) {
    if (r.points.empty()) {
      throw Error(ErrorCode::kInvalidProblem, "simulate: replay path '" + r.name + "' is empty");
    }
  }
  const Geometry<D>& g = p.geometry();
  if (!same_extents(g, potential.v.geometry())) {
    throw Error(ErrorCode::kUsage, "simulate: the potential was solved on another grid");
  }
  const std::optional<Index<D>> sc = g.cell_at(start);
  if (!sc || !is_admissible(potential.state[*sc])) {
    throw Error(ErrorCode::kInvalidProblem,
                std::string("simulate: the start is not in an admissible ") + kCellWord<D>);
  }

  const PathProgress<D> nominal(ghpf_path);
  BasicSimulationResult<D> out;
  Setup<D> s{p, o, start, goal};
  const double h = g.resolution;
  s.dt = o.dt > 0.0 ? o.dt : 0.25 * h / o.speed;
  s.step = o.speed * s.dt;
  s.time_limit = o.time_limit > 0.0 ? o.time_limit : 4.0 * nominal.length() / o.speed + 10.0;
  s.goal_radius = o.goal_radius > 0.0 ? o.goal_radius : h;
  s.lookahead = o.lookahead > 0.0 ? o.lookahead : 2.0 * h;
  // Far enough to catch up with the path after a kick, short enough not to jump a fold of it.
  s.window = 2.0 * (s.lookahead + o.kick_size + s.step);
  if (s.time_limit / s.dt > static_cast<double>(kMaxSteps)) {
    throw Error(ErrorCode::kUsage, "simulate: time limit / dt is more than 2e7 steps");
  }
  out.dt = s.dt;
  out.time_limit = s.time_limit;
  out.goal_radius = s.goal_radius;
  out.lookahead = s.lookahead;

  const Policy<D> policy(potential);
  PolicyController<D> policy_agent(potential, policy, s);
  std::vector<BasicTrialResult<D>> trials;
  auto check_stop = [&control] {
    if (control.stop.stop_requested()) throw Error(ErrorCode::kCancelled, "simulate: cancelled");
  };
  for (int k = 0; k < o.trials; ++k) {
    check_stop();
    trials.push_back(run_trial(s, policy_agent, nominal, KickStream<D>(o.seed, k, o.kick_rate),
                               k < o.recorded_trials));
  }
  out.policy = summarise<D>("policy", ghpf_path, std::move(trials));

  for (const BasicReplayPath<D>& r : replays) {
    const PathProgress<D> fixed(r.points);
    std::vector<BasicTrialResult<D>> replay_trials;
    for (int k = 0; k < o.trials; ++k) {
      check_stop();
      TrackController<D> tracker(fixed, s);
      OpenLoopController<D> open_loop(fixed, s);
      Controller<D>& agent = r.mode == ReplayMode::kTrack ? static_cast<Controller<D>&>(tracker)
                                                          : static_cast<Controller<D>&>(open_loop);
      replay_trials.push_back(
          run_trial(s, agent, fixed, KickStream<D>(o.seed, k, o.kick_rate), k < o.recorded_trials));
    }
    out.replays.push_back(summarise<D>(r.name, r.points, std::move(replay_trials)));
  }
  return out;
}

#define GHPF_INSTANTIATE_SIMULATE(D)                                             \
  template BasicSimulationResult<D> simulate<D>(                                 \
      const Fitness<D>&, const BasicPotential<D>&, const Vec<D>&, const Vec<D>&, \
      std::span<const Vec<D>>, std::span<const BasicReplayPath<D>>,              \
      const BasicSimulateOptions<D>&, const SolveControl&);
GHPF_INSTANTIATE_SIMULATE(2)
GHPF_INSTANTIATE_SIMULATE(3)
#undef GHPF_INSTANTIATE_SIMULATE

}  // namespace ghpf
