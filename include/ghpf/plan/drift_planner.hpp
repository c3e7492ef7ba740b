// SPDX-License-Identifier: Apache-2.0
// The drift-sensitive GHPF, eq. (15)-(17): P depends on the angle between -grad V and Psi, on
// a map or in a volume.
#pragma once

#include <functional>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/plan/planner.hpp"
#include "ghpf/potential/drift_field.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf {

/// Parameters of the drift solve (docs/drift.md). Defaults in brackets.
struct DriftOptions {
  PotentialOptions potential{};  ///< solver, linear tolerance, floor of the inner solves
  /// Smallest drift utility, in (0, 1]: eq. (15) with K = 1 gives P = (1 + cos Theta) / 2,
  /// which is 0 straight against the drift and would cut the map; it is mapped onto
  /// [min_utility, 1] [0.2] so every admissible cell keeps conducting (Prop. 1 needs P > 0 off
  /// O); smaller values follow the drift harder but converge more slowly (docs/drift.md).
  double min_utility = 0.2;
  double damping = 0.5;        ///< first relaxation factor omega of the Picard step, (0, 1] [0.5]
  double residual_tol = 1e-6;  ///< stop: relative residual of eq. (17) at the iterate [1e-6]
  double change_tol = 1e-5;    ///< stop: and max |V_{k+1} - V_k| over the unknowns [1e-5]
  int max_outer = 60;          ///< outer iterations before Error(kNotConverged) [60]
  /// Inexact inner solves: each linear solve stops at max(potential rel_tol, forcing * the
  /// current outer residual) [0.1]; the final iterate is still held to residual_tol.
  double forcing = 0.1;
  /// Anderson acceleration of the fixed point over the last `anderson_depth` steps [5]; 0 is
  /// the plain damped Picard iteration.
  int anderson_depth = 5;
};

/// One outer (Picard) iteration, as reported to the caller.
struct DriftIterate {
  int iteration = 0;          ///< 0 = the drift-blind field
  double residual = 0.0;      ///< relative residual of eq. (17) at this iterate
  double change = 0.0;        ///< max |V_k - V_{k-1}| over the unknowns (0 at iteration 0)
  double damping = 0.0;       ///< omega used for the step that follows
  int linear_iterations = 0;  ///< of the linear solve that follows (0 once converged)
};

struct DriftReport {
  int outer_iterations = 0;  ///< Picard steps taken (0: the drift-blind V already solves it)
  double residual = 0.0;     ///< of the returned V
  double change = 0.0;       ///< last max |V_k - V_{k-1}|
  bool converged = false;
  int linear_solves = 0;      ///< linear solves including the drift-blind one
  int linear_iterations = 0;  ///< their iterations, summed
  std::vector<DriftIterate> history;
};

/// The drift solve on a map (DriftPotential) or a volume (VolumeDriftPotential).
template <int D>
struct BasicDriftPotential {
  BasicPotential<D> potential;  ///< the drift-aware V; faces are those of the last P (volumes too)
  BasicPotential<D> blind;      ///< the plain GHPF on the same grid (the start of the iteration)
  Field<double, D> utility;     ///< the drift utility (eq. 15, floored) of the returned V, [0, 1]
  DriftReport report;
};
using DriftPotential = BasicDriftPotential<2>;
using VolumeDriftPotential = BasicDriftPotential<3>;

/// Eq. (15) with K = 1 and its degenerate cases made explicit: cos Theta between u = -grad V and
/// Psi, computed as u.Psi / (sqrt(|u|^2 + u_eps^2) sqrt(|Psi|^2 + psi_eps^2)), so that
/// cos Theta -> 0 (the neutral value of a cross current) where |u| << u_eps (flat V) or
/// |Psi| << psi_eps (no drift); then mapped onto [min_utility, 1]. Theta is the angle between
/// the two vectors in the plane or in space alike.
template <int D>
double drift_utility(const Vec<D>& u, const std::type_identity_t<Vec<D>>& psi, double u_eps,
                     double psi_eps, double min_utility);

/// The utility of every admissible cell for the field `potential` (u at the cell centres);
/// u_eps = 1e-3 x mean |u| over the admissible cells, psi_eps = 1e-3 x max |Psi|. Forbidden and
/// excluded cells get 0.
template <int D>
Field<double, D> drift_utility_field(const BasicPotential<D>& potential,
                                     const BasicDriftField<D>& drift, double min_utility);

/// Called after each outer iteration; the library never prints.
using DriftProgress = std::function<void(const DriftIterate&)>;

/// Solves eq. (17): div(P_map P_drift(grad V) grad V) = 0, V(start) = 1, V(goal) = 0, P = 0 on O,
/// as the fixed point V = S(P(V)), where S solves the linear GHPF (eq. 10) warm-started from the
/// iterate: the damped step V + omega (S(P(V)) - V), Anderson-accelerated over the last
/// anderson_depth steps. When the residual grows the history is dropped and omega halves; while
/// it falls omega grows back (x1.5, up to 1). Throws what solve_potential throws, Error(kUsage) for
/// bad options or a drift on another grid, and Error(kNotConverged) after max_outer iterations.
/// The same equation and iteration on a volume (7-point operator, 3D gradient and drift).
template <int D>
BasicDriftPotential<D> solve_drift_potential(
    const Fitness<D>& p, std::type_identity_t<Index<D>> start, std::type_identity_t<Index<D>> goal,
    const BasicDriftField<D>& drift, const DriftOptions& options = {},
    const SolveControl& control = {}, const DriftProgress& on_iterate = {});

template <int D>
struct BasicDriftPlanResult {
  BasicPlanResult<D> aware;  ///< plan on the drift-aware field
  BasicPlanResult<D> blind;  ///< plan on the plain GHPF, for comparison
  Field<double, D> utility;
  DriftReport report;
};
using DriftPlanResult = BasicDriftPlanResult<2>;
using VolumeDriftPlanResult = BasicDriftPlanResult<3>;

/// plan() with drift: solve eq. (17), trace eq. (7) on it and on the drift-blind field. Start and
/// goal in world metres; a map or a volume.
template <int D>
BasicDriftPlanResult<D> plan_with_drift(
    const Fitness<D>& p, const std::type_identity_t<Vec<D>>& start,
    const std::type_identity_t<Vec<D>>& goal, const BasicDriftField<D>& drift,
    const DriftOptions& options = {}, const TraceOptions& trace = {},
    const SolveControl& control = {}, const DriftProgress& on_iterate = {});

}  // namespace ghpf
