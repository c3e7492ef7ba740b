// SPDX-License-Identifier: Apache-2.0
#include "ghpf/potential/screened_potential.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <utility>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "potential/potential_detail.hpp"

namespace ghpf {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The face layout of a StencilSystem read as up to three axes with strides 1, nx, nx ny. The
// last column / row / layer carries conductance 0, so reading the face "below" cell c at
// c - stride needs only c >= stride: across a row or layer boundary it reads a zero face.
// The 9-point stencil adds two diagonal directions after the face axes, strides nx + 1
// (northeast) and nx - 1 (northwest), laid out the same way (0 where the far cell leaves the
// grid, so a read across a row boundary again meets a zero). `faces` counts the face axes only:
// the guarantee (a lower face neighbour) is about them, since the policy steers on faces.
struct Axes {
  int count = 0;
  int faces = 0;
  std::size_t stride[5]{};
  const double* face[5]{};
  std::size_t n = 0;
};

Axes axes_of(const StencilSystem& s, const ScreenedOptions& o);

Axes axes_of(const StencilSystem& s) {
  Axes a;
  a.n = s.size();
  a.stride[0] = 1;
  a.face[0] = s.east.data();
  a.stride[1] = static_cast<std::size_t>(s.nx);
  a.face[1] = s.north.data();
  a.count = s.ny > 1 ? 2 : 1;
  if (s.has_up()) {
    a.stride[2] = s.layer();
    a.face[2] = s.up.data();
    a.count = 3;
  }
  a.faces = a.count;
  return a;
}

Axes axes_of(const StencilSystem& s, const ScreenedOptions& o) {
  Axes a = axes_of(s);
  if (o.northeast.empty() && o.northwest.empty()) return a;
  if (s.has_up() || s.nx < 2 || s.ny < 2 || o.northeast.size() != a.n ||
      o.northwest.size() != a.n) {
    throw Error(ErrorCode::kUsage,
                "the 9-point stencil needs a map of at least 2 x 2 cells and one diagonal face "
                "per cell in each direction");
  }
  a.stride[a.count] = static_cast<std::size_t>(s.nx) + 1;
  a.face[a.count++] = o.northeast.data();
  a.stride[a.count] = static_cast<std::size_t>(s.nx) - 1;
  a.face[a.count++] = o.northwest.data();
  return a;
}

double face_below(const Axes& a, int axis, std::size_t c) {
  return c >= a.stride[axis] ? a.face[axis][c - a.stride[axis]] : 0.0;
}

// The discrete equation of cell c with v known at the accepted neighbours, the others modelled:
// along an axis with one accepted side at value a, the other side at 2 v - a (v linear); along
// an axis with neither side accepted, both at v (their terms cancel against S_c). Solves
//   sum_acc sigma e^{(v - a)/eps} + sum_opp sigma e^{-(v - a)/eps} = R
// (R = the conductances of the axes with an accepted side + 1/eps^2) for the largest root by
// Newton from the right: the left side is convex in v and, without the opposite terms, has the
// closed-form root that bounds it from above.
double local_solve(const Axes& ax, std::size_t c, const std::vector<double>& v,
                   const std::vector<std::uint8_t>& accepted, double eps, double r) {
  double sa[10], aa[10], so[10], ao[10];
  int na = 0;
  int no = 0;
  double big_r = r;
  double m = kInf;
  for (int axis = 0; axis < ax.count; ++axis) {
    const std::size_t st = ax.stride[axis];
    const double sm = face_below(ax, axis, c);
    const double sp = ax.face[axis][c];
    const bool am = sm > 0.0 && accepted[c - st];
    const bool ap = sp > 0.0 && accepted[c + st];
    if (am) {
      sa[na] = sm;
      aa[na++] = v[c - st];
      big_r += sm;
      m = std::min(m, v[c - st]);
    }
    if (ap) {
      sa[na] = sp;
      aa[na++] = v[c + st];
      big_r += sp;
      m = std::min(m, v[c + st]);
    }
    if (am && !ap && sp > 0.0) {
      so[no] = sp;
      ao[no++] = v[c - st];
      big_r += sp;
    }
    if (ap && !am && sm > 0.0) {
      so[no] = sm;
      ao[no++] = v[c + st];
      big_r += sm;
    }
  }
  if (na == 0) return kInf;
  double sum = 0.0;
  for (int k = 0; k < na; ++k) sum += sa[k] * std::exp(-(aa[k] - m) / eps);
  double x = m + eps * std::log(big_r / sum);
  for (int it = 0; it < 30 && no > 0; ++it) {
    double g = -big_r;
    double dg = 0.0;
    for (int k = 0; k < na; ++k) {
      const double e = sa[k] * std::exp((x - aa[k]) / eps);
      g += e;
      dg += e;
    }
    for (int k = 0; k < no; ++k) {
      const double e = so[k] * std::exp(-(x - ao[k]) / eps);
      g += e;
      dg -= e;
    }
    if (!(dg > 0.0)) break;
    const double step = eps * g / dg;
    x -= step;
    if (std::abs(step) <= 1e-12 * (1.0 + std::abs(x))) break;
  }
  return std::max(x, m);
}

// The Gauss-Seidel update of cell c in logs: v_c = eps ln(S_c + r) - eps LSE_n(ln sigma_n -
// v_n / eps), shifted by the smallest neighbour so that no exponent overflows or underflows.
double lse_update(const Axes& ax, std::size_t c, const std::vector<double>& v, double log_diag,
                  double eps) {
  double s[10], w[10];
  int k = 0;
  double m = kInf;
  for (int axis = 0; axis < ax.count; ++axis) {
    const std::size_t st = ax.stride[axis];
    const double sm = face_below(ax, axis, c);
    const double sp = ax.face[axis][c];
    if (sm > 0.0) {
      s[k] = sm;
      w[k] = v[c - st];
      m = std::min(m, w[k++]);
    }
    if (sp > 0.0) {
      s[k] = sp;
      w[k] = v[c + st];
      m = std::min(m, w[k++]);
    }
  }
  double sum = 0.0;
  for (int q = 0; q < k; ++q) sum += s[q] * std::exp(-(w[q] - m) / eps);
  return log_diag + m - eps * std::log(sum);
}

// Whether cell c has a face neighbour (positive conductance) with a strictly lower v.
bool has_lower_neighbour(const Axes& ax, std::size_t c, const std::vector<double>& v) {
  for (int axis = 0; axis < ax.faces; ++axis) {
    const std::size_t st = ax.stride[axis];
    if (face_below(ax, axis, c) > 0.0 && v[c - st] < v[c]) return true;
    if (ax.face[axis][c] > 0.0 && v[c + st] < v[c]) return true;
  }
  return false;
}

double log_diag_of(const Axes& ax, std::size_t c, double r, double eps) {
  double s = r;
  for (int axis = 0; axis < ax.count; ++axis) s += face_below(ax, axis, c) + ax.face[axis][c];
  return eps * std::log(s);
}

// visit(d) for each face neighbour d of c across a face of sigma > 0, axis by axis, the lower
// side first.
template <class Visit>
void for_each_open_neighbour(const Axes& ax, std::size_t c, Visit&& visit) {
  for (int axis = 0; axis < ax.faces; ++axis) {
    const std::size_t st = ax.stride[axis];
    for (int side = 0; side < 2; ++side) {
      const double sigma = side == 0 ? face_below(ax, axis, c) : ax.face[axis][c];
      if (!(sigma > 0.0)) continue;
      visit(side == 0 ? c - st : c + st);
    }
  }
}

// Gauss-Seidel updates of the cells left without a lower neighbour, and of the neighbours an
// update leaves without one, until none is left: a partly converged iterate need not obey the
// maximum principle (the sweeps are not monotone from the first pass), but every single update
// does, with a margin of eps ln(1 + r / S_c) (at least 0.07 cells at eps = 3.5 h): v_c =
// T(v)_c > min_n v_n. Returns the updates made; stops after `budget` of them.
std::size_t repair_minima(const Axes& ax, std::vector<double>& v,
                          const std::vector<std::uint8_t>& is_goal, double eps, double r,
                          std::size_t budget) {
  std::vector<std::size_t> queue;
  std::vector<std::uint8_t> queued(ax.n, 0);
  for (std::size_t c = 0; c < ax.n; ++c) {
    if (!is_goal[c] && std::isfinite(v[c]) && !has_lower_neighbour(ax, c, v)) {
      queue.push_back(c);
      queued[c] = 1;
    }
  }
  std::size_t updates = 0;
  while (!queue.empty() && updates < budget) {
    const std::size_t c = queue.back();
    queue.pop_back();
    queued[c] = 0;
    if (has_lower_neighbour(ax, c, v)) continue;
    v[c] = lse_update(ax, c, v, log_diag_of(ax, c, r, eps), eps);
    ++updates;
    for_each_open_neighbour(ax, c, [&](std::size_t d) {
      if (is_goal[d] || queued[d] || has_lower_neighbour(ax, d, v)) return;
      queue.push_back(d);
      queued[d] = 1;
    });
    if (!queued[c] && !has_lower_neighbour(ax, c, v)) {  // rounding: try it again later
      queue.push_back(c);
      queued[c] = 1;
    }
  }
  return updates;
}

// The 9-point stencil's guarantee: an update is above its lowest neighbour, which may be a
// diagonal one, so repair_minima's updates need not settle (measured: its budget spent on steep
// noise). Instead, in Dijkstra order from the goals over the face graph, each cell keeps its v
// if that is above the face neighbour that reached it first and is lifted just above it
// otherwise: w_c = max(v_c, w_n + margin). Keys only grow along the order, so every non-goal
// cell ends with a face neighbour strictly lower; cells already in order keep their v.
// O(N log N). Returns the cells lifted.
std::size_t lift_minima(const Axes& ax, std::vector<double>& v,
                        const std::vector<std::uint8_t>& is_goal) {
  bool any = false;  // most fields need no lift: skip the ordered pass then (O(N) to check)
  for (std::size_t c = 0; c < ax.n && !any; ++c) {
    any = !is_goal[c] && std::isfinite(v[c]) && !has_lower_neighbour(ax, c, v);
  }
  if (!any) return 0;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  std::vector<double> key(ax.n, kInf);
  std::vector<std::uint8_t> done(ax.n, 0);
  for (std::size_t c = 0; c < ax.n; ++c) {
    if (is_goal[c]) {
      key[c] = v[c];
      heap.push({v[c], c});
    }
  }
  std::size_t lifted = 0;
  while (!heap.empty()) {
    const auto [k, c] = heap.top();
    heap.pop();
    if (done[c] || k > key[c]) continue;
    done[c] = 1;
    if (k != v[c]) {
      v[c] = k;
      ++lifted;
    }
    const double above = k + 1e-9 * (1.0 + std::abs(k));
    for_each_open_neighbour(ax, c, [&](std::size_t d) {
      if (done[d] || !std::isfinite(v[d])) return;
      const double kd = std::max(v[d], above);
      if (kd < key[d]) {
        key[d] = kd;
        heap.push({kd, d});
      }
    });
  }
  return lifted;
}

void check_stop(const SolveControl& control) {
  if (control.stop.stop_requested()) {
    throw Error(ErrorCode::kCancelled, "screened solve: cancelled");
  }
}

}  // namespace

ScreenedField solve_screened(const StencilSystem& faces, std::span<const std::size_t> goals,
                             const ScreenedOptions& options, const SolveControl& control) {
  const double eps = options.epsilon_cells;
  if (!(eps > 0.0) || !std::isfinite(eps)) {
    throw Error(ErrorCode::kUsage, "the screening length epsilon must be positive");
  }
  const Axes ax = axes_of(faces, options);
  const std::size_t n = ax.n;
  const double r = 1.0 / (eps * eps);  // h^2 / eps^2 with h = 1
  ScreenedField out;
  std::vector<double>& v = out.v;
  v.assign(n, kInf);
  std::vector<std::uint8_t> accepted(n, 0);
  std::vector<std::uint8_t> is_goal(n, 0);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (const std::size_t g : goals) {
    v[g] = 0.0;
    is_goal[g] = 1;
    heap.push({0.0, g});
  }
  // First pass, in Dijkstra order: a near-converged v (the cells' equations solved with the
  // lower side known), and the cells the goal reaches.
  std::vector<std::size_t> order;
  order.reserve(n);
  while (!heap.empty()) {
    const auto [value, c] = heap.top();
    heap.pop();
    if (accepted[c] || value > v[c]) continue;
    accepted[c] = 1;
    if (!is_goal[c]) order.push_back(c);
    if ((order.size() & 0xffff) == 0) check_stop(control);
    for (int axis = 0; axis < ax.count; ++axis) {
      const std::size_t st = ax.stride[axis];
      for (int side = 0; side < 2; ++side) {
        const double sigma = side == 0 ? face_below(ax, axis, c) : ax.face[axis][c];
        if (!(sigma > 0.0)) continue;
        const std::size_t d = side == 0 ? c - st : c + st;
        if (accepted[d]) continue;
        const double t = local_solve(ax, d, v, accepted, eps, r);
        if (t < v[d]) {
          v[d] = t;
          heap.push({t, d});
        }
      }
    }
  }
  out.reached = order.size() + goals.size();
  // The sweeps run in memory order, forwards and backwards in turn: as good for the paths as
  // sweeping along the Dijkstra order and back (measured: the same risk and turning on graded
  // 256^2 maps at 16 sweeps), and 4x faster, since the Dijkstra order jumps about in memory.
  std::sort(order.begin(), order.end());
  // eps ln(S_c + r) per cell, in the order of the sweeps (sequential reads).
  std::vector<double> log_diag(order.size());
  for (std::size_t q = 0; q < order.size(); ++q) {
    const std::size_t c = order[q];
    double s = r;
    for (int axis = 0; axis < ax.count; ++axis) s += face_below(ax, axis, c) + ax.face[axis][c];
    log_diag[q] = eps * std::log(s);
  }
  // Gauss-Seidel sweeps, alternately forwards and backwards. Each is a linear
  // Gauss-Seidel sweep on u (u_c = sum sigma u_n / (S_c + r)), so they converge from any
  // positive u; in logs no cell underflows, however far it lies from the goal.
  out.last_change = kInf;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    check_stop(control);
    double change = 0.0;
    const std::size_t m = order.size();
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t idx = (sweep % 2 == 0) ? q : m - 1 - q;
      const std::size_t c = order[idx];
      const double x = lse_update(ax, c, v, log_diag[idx], eps);
      change = std::max(change, std::abs(x - v[c]));
      v[c] = x;
    }
    out.sweeps = sweep + 1;
    out.last_change = change;
    if (control.progress) control.progress(out.sweeps, change);
    if (change <= options.tolerance_cells) break;
  }
  out.converged = out.last_change <= options.tolerance_cells;
  out.repairs = ax.faces == ax.count
                    ? repair_minima(ax, v, is_goal, eps, r, 64 * (order.size() + 1))
                    : lift_minima(ax, v, is_goal);
  if (order.empty()) {
    out.last_change = 0.0;
    out.converged = true;
  }
  return out;
}

std::size_t count_local_minima(const StencilSystem& faces, std::span<const double> v,
                               std::span<const std::size_t> goals) {
  const Axes ax = axes_of(faces);
  std::vector<std::uint8_t> is_goal(ax.n, 0);
  for (const std::size_t g : goals) is_goal[g] = 1;
  std::size_t bad = 0;
  for (std::size_t c = 0; c < ax.n; ++c) {
    if (is_goal[c] || !std::isfinite(v[c])) continue;
    bool lower = false;
    for (int axis = 0; axis < ax.count && !lower; ++axis) {
      const std::size_t st = ax.stride[axis];
      if (face_below(ax, axis, c) > 0.0 && v[c - st] < v[c]) lower = true;
      if (ax.face[axis][c] > 0.0 && v[c + st] < v[c]) lower = true;
    }
    if (!lower) ++bad;
  }
  return bad;
}

double fitted_risk_conductance(double cost_cells, double epsilon_cells) {
  // r q / (1 - q)^2 with q = e^{-c / eps} is r / (2 (cosh(c / eps) - 1)) without the overflow
  // of cosh; -expm1 keeps 1 - q accurate where c / eps is small (sigma -> 1 / c^2 there).
  const double x = cost_cells / epsilon_cells;
  const double one_minus_q = -std::expm1(-x);
  const double sigma = std::exp(-x) / (epsilon_cells * epsilon_cells * one_minus_q * one_minus_q);
  return std::max(sigma, kMinFittedConductance);
}

double fitted_diagonal_conductance(double cost_cells, double epsilon_cells) {
  // sigma_d = sigma_row (A - 2B) / (C - 4B) with A = 4 sinh^2(x/2), B = 4 sinh^2(y/2),
  // C - 4B = 16 sinh^4(y/2), x = c / eps, y = x / sqrt 2: the pair (sigma_axis, sigma_d) for
  // which plane waves along an axis and along a diagonal both decay at exactly the cost
  // (sigma_axis + 2 sigma_d = sigma_row; 2 sigma_axis B + sigma_d C = 1 / eps^2).
  const double x = cost_cells / epsilon_cells;
  const double y = x / std::sqrt(2.0);
  const double row = fitted_risk_conductance(cost_cells, epsilon_cells);
  double ratio = 0.0;
  if (x > 40.0) {
    ratio = std::exp(x - 2.0 * y) - 2.0 * std::exp(-y);  // the sinh by their exponentials
  } else {
    const double sx = std::sinh(0.5 * x);
    const double sy = std::sinh(0.5 * y);
    ratio = (4.0 * sx * sx - 8.0 * sy * sy) / (16.0 * sy * sy * sy * sy);
  }
  return std::max(row * ratio, kMinFittedConductance);
}

template <int D>
FaceConductances fitted_risk_faces(const Fitness<D>& p, double epsilon_cells) {
  return detail::faces_from(p, [epsilon_cells](double a, double b) {
    if (!(a > 0.0) || !(b > 0.0)) return 0.0;  // no face into P = 0
    return fitted_risk_conductance(0.5 * (1.0 / a + 1.0 / b), epsilon_cells);
  });
}

NinePointFaces fitted_nine_point_faces(const FitnessMap& p, double epsilon_cells) {
  const GridGeometry& g = p.geometry();
  const std::size_t n = g.cell_count();
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  const std::vector<double>& s = p.storage();
  const auto cost = [&](std::size_t a, std::size_t b) { return 0.5 * (1.0 / s[a] + 1.0 / s[b]); };
  NinePointFaces out;
  out.northeast.assign(n, 0.0);
  out.northwest.assign(n, 0.0);
  // A diagonal is open where all four cells of its 2 x 2 block have P > 0 (no corner cutting,
  // as least_risk); its cost is its two end cells' (the segment crosses only them).
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      if (!(s[c] > 0.0 && s[c + 1] > 0.0 && s[c + nx] > 0.0 && s[c + nx + 1] > 0.0)) continue;
      out.northeast[c] = fitted_diagonal_conductance(cost(c, c + nx + 1), epsilon_cells);
      out.northwest[c + 1] = fitted_diagonal_conductance(cost(c + 1, c + nx), epsilon_cells);
    }
  }
  // An axis face takes the row's fitted conductance less half of each open diagonal of the two
  // blocks beside it, so that a plane wave along the axis sees exactly the row's conductance
  // (sigma_axis + 2 sigma_diagonal on uniform P) and a one-cell corridor, whose blocks are all
  // closed, is costed as a row. At least a third of the row's, should a steep P make the
  // diagonals outweigh it: the stencil stays positive.
  out.axis.east.assign(n, 0.0);
  out.axis.north.assign(n, 0.0);
  const auto ne = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < g.nx && j < g.ny ? out.northeast[g.index(i, j)] : 0.0;
  };
  const auto nw = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < g.nx && j < g.ny ? out.northwest[g.index(i, j)] : 0.0;
  };
  const auto axis_face = [&](double row, double beside) {
    return std::max(std::max(row - 0.5 * beside, row / 3.0), kMinFittedConductance);
  };
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      if (!(s[c] > 0.0)) continue;
      if (i + 1 < g.nx && s[c + 1] > 0.0) {
        const double row = fitted_risk_conductance(cost(c, c + 1), epsilon_cells);
        out.axis.east[c] =
            axis_face(row, ne(i, j) + nw(i + 1, j) + ne(i, j - 1) + nw(i + 1, j - 1));
      }
      if (j + 1 < g.ny && s[c + nx] > 0.0) {
        const double row = fitted_risk_conductance(cost(c, c + nx), epsilon_cells);
        out.axis.north[c] = axis_face(row, ne(i, j) + nw(i + 1, j) + ne(i - 1, j) + nw(i, j));
      }
    }
  }
  return out;
}

template FaceConductances fitted_risk_faces<2>(const Fitness<2>&, double);
template FaceConductances fitted_risk_faces<3>(const Fitness<3>&, double);

void check_risk_options(const PotentialOptions& options) {
  if (options.gamma != 1.0) {
    throw Error(ErrorCode::kUsage,
                "the risk objective fixes sigma = P^2 (cost density 1/P); gamma must stay 1");
  }
  if (options.floor != 0.0) {
    throw Error(ErrorCode::kUsage,
                "the risk objective keeps P = 0 cells forbidden; floor must stay 0");
  }
  if (options.setting != HpfSetting::kNeumann) {
    std::string msg =
        "the risk objective is its own boundary value problem (u = 1 at the goal, screened); it "
        "cannot take the ";
    msg.append(hpf_setting_name(options.setting)).append(" setting");
    throw Error(ErrorCode::kUsage, msg);
  }
  if (!(options.epsilon_cells == 0.0 ||
        (options.epsilon_cells > 0.0 && options.epsilon_cells <= 1000.0))) {
    throw Error(ErrorCode::kUsage, "epsilon must lie in (0, 1000] cells (0: the default)");
  }
  if (options.risk_faces != RiskFaces::kMean && options.risk_faces != RiskFaces::kFitted &&
      options.risk_faces != RiskFaces::kFitted9) {
    throw Error(ErrorCode::kUsage, "risk_faces must be mean, fitted or fitted9");
  }
}

namespace {

ScreenedOptions screened_options(const PotentialOptions& options) {
  ScreenedOptions s;
  if (options.epsilon_cells > 0.0) s.epsilon_cells = options.epsilon_cells;
  // The linear solvers' iteration limit is the sweeps' (0: the default); their relative
  // tolerance does not translate (the sweeps stop on the change of v, in cells).
  if (options.solver_params.max_iterations > 0) s.max_sweeps = options.solver_params.max_iterations;
  return s;
}

// Runs the kernel and fills the parts of a result that 2D and 3D share: the report, the states
// (goal kSink, reached kActive, P > 0 unreached kExcluded), v in metres with the largest finite
// v in the cells that are not admissible.
template <class States>
void finish(const StencilSystem& sys, std::size_t goal, const std::vector<double>& p,
            double resolution, const PotentialOptions& options, const NinePointFaces& nine,
            const SolveControl& control, std::vector<double>& v_out, States& state,
            std::size_t& forbidden, std::size_t& excluded, std::size_t& unknowns,
            SolveReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  ScreenedOptions so = screened_options(options);
  so.northeast = nine.northeast;
  so.northwest = nine.northwest;
  const std::size_t goals[1] = {goal};
  ScreenedField f = solve_screened(sys, goals, so, control);
  // The discrete maximum principle holds at the fixed point with a margin of eps ln(1 + r/S_c)
  // per cell; should the tolerance leave a cell without a lower neighbour, sweep on.
  std::size_t minima = count_local_minima(sys, f.v, goals);
  for (int extra = 0; minima > 0 && extra < 4; ++extra) {
    so.tolerance_cells *= 1e-3;
    so.max_sweeps = 2000;
    f = solve_screened(sys, goals, so, control);
    minima = count_local_minima(sys, f.v, goals);
  }
  report.solver = "screened-lse";
  report.iterations = f.sweeps;
  report.final_residual = f.last_change;
  report.relative_residual = f.last_change;
  report.converged = f.converged && minima == 0;
  report.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (minima > 0) {
    std::ostringstream msg;
    msg << "screened solve left " << minima << " cells without a lower neighbour after " << f.sweeps
        << " sweeps (last change " << f.last_change << " cells)";
    throw Error(ErrorCode::kNotConverged, msg.str());
  }
  double top = 0.0;
  for (const double x : f.v) {
    if (std::isfinite(x)) top = std::max(top, x);
  }
  const std::size_t n = f.v.size();
  v_out.assign(n, top * resolution);
  auto& s = state.storage();
  for (std::size_t c = 0; c < n; ++c) {
    if (std::isfinite(f.v[c])) {
      v_out[c] = f.v[c] * resolution;
      s[c] = c == goal ? CellState::kSink : CellState::kActive;
      if (c != goal) ++unknowns;
    } else if (p[c] > 0.0) {
      s[c] = CellState::kExcluded;
      ++excluded;
    } else {
      s[c] = CellState::kForbidden;
      ++forbidden;
    }
  }
}

}  // namespace

template <int D>
BasicPotential<D> solve_screened_potential(const Fitness<D>& p, Index<D> goal,
                                           const PotentialOptions& options,
                                           const SolveControl& control) {
  validate_fitness(p);
  check_risk_options(options);
  detail::check_endpoint(p, goal, "goal");
  const Geometry<D>& g = p.geometry();
  BasicPotential<D> out;
  for (int axis = 0; axis < D; ++axis) out.start[axis] = -1;
  out.goal = goal;
  out.setting = HpfSetting::kNeumann;
  // sigma = P^2 (cost density 1/P: Varadhan's metric is sigma^{-1/2}), harmonic mean per face,
  // or the exponentially fitted faces of the same cost (RiskFaces).
  const double eps = screened_options(options).epsilon_cells;
  NinePointFaces nine;
  FaceConductances faces;
  if (options.risk_faces == RiskFaces::kFitted9) {
    if constexpr (D == 3) {
      throw Error(ErrorCode::kUsage,
                  "risk faces fitted9 (the 9-point stencil) are 2D only; a volume takes mean or "
                  "fitted (7-point)");
    } else {
      nine = fitted_nine_point_faces(p, eps);
      faces = std::move(nine.axis);
    }
  } else if (options.risk_faces == RiskFaces::kFitted) {
    faces = fitted_risk_faces(p, eps);
  } else {
    faces = face_conductances(conductivity(p, 2.0, 0.0));
  }
  StencilSystem sys;
  sys.nx = g.nx;
  sys.ny = g.ny;
  if constexpr (D == 3) sys.nz = g.nz;
  if constexpr (D == 2) {
    out.faces = faces;  // maps keep their faces; volumes do not (potential.hpp)
  }
  sys.east = std::move(faces.east);
  sys.north = std::move(faces.north);
  sys.up = std::move(faces.up);
  out.state = Field<CellState, D>(g, CellState::kForbidden);
  Field<double, D> v(g, 0.0);
  finish(sys, g.index(goal), p.storage(), g.resolution, options, nine, control, v.storage(),
         out.state, out.forbidden_cells, out.excluded_cells, out.unknowns, out.report);
  out.v = std::move(v);
  return out;
}

template BasicPotential<2> solve_screened_potential<2>(const Fitness<2>&, Index<2>,
                                                       const PotentialOptions&,
                                                       const SolveControl&);
template BasicPotential<3> solve_screened_potential<3>(const Fitness<3>&, Index<3>,
                                                       const PotentialOptions&,
                                                       const SolveControl&);

}  // namespace ghpf
