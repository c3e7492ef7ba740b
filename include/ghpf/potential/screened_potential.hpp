// SPDX-License-Identifier: Apache-2.0
// The risk objective: a screened Poisson (Varadhan) field whose log is the least risk to the
// goal, so that its streamlines approach the least-risk path that Prop. 7 promises.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"
#include "ghpf/solver/stencil.hpp"

namespace ghpf {

/// The default screening length eps, in cells. eps P below about one cell under-costs low-P
/// cells (in 1D a cell costs eps arccosh(1 + h^2 / (2 eps^2 P^2)) instead of h / P); 3-4 cells
/// keep the paths within about 1 % of the optimum on graded maps (docs/benchmarks.md).
inline constexpr double kDefaultRiskEpsilonCells = 3.5;

/// How the log-domain solve runs.
struct ScreenedOptions {
  double epsilon_cells = kDefaultRiskEpsilonCells;  ///< eps / h, > 0
  /// The sweeps stop when no cell's v changed by more than this (cells of risk) in one sweep.
  double tolerance_cells = 1e-3;
  /// At most this many Gauss-Seidel sweeps after the first pass. The default stops well before
  /// the fixed point: the sweeps smooth the first pass's local errors quickly, but a smooth
  /// error moves out by about a cell per sweep (the soft-min policy's backward weight is about
  /// 1/3 at eps = 3.5 h), so full convergence takes O(map width) sweeps, while the paths do not
  /// change measurably after a few (docs/benchmarks.md). The discrete maximum principle is
  /// checked on the field returned, whatever the count.
  int max_sweeps = 16;
  /// The 9-point stencil (2D only; both empty: 5-point, or 7-point in a volume): conductances
  /// of the diagonal couplings in the face layout, northeast[c] joining cell (i, j) with
  /// (i + 1, j + 1), northwest[c] joining (i, j) with (i - 1, j + 1), 0 where the far cell leaves
  /// the grid. They enter the cells' equations as any face does; the guarantee stays about the
  /// face neighbours (a cell whose update leaves it below every face neighbour is lifted just
  /// above the lowest). The spans must outlive the call.
  std::span<const double> northeast;
  std::span<const double> northwest;
};

/// What the kernel returns: v = -eps ln u per cell in cells of risk (0 at the goals, infinity
/// where no face of positive conductance connects the cell to a goal).
struct ScreenedField {
  std::vector<double> v;
  int sweeps = 0;            ///< Gauss-Seidel sweeps after the ordered first pass
  double last_change = 0.0;  ///< the largest change of v in the last sweep, cells
  bool converged = false;    ///< last_change <= tolerance_cells
  std::size_t reached = 0;   ///< cells with a finite v, goals included
  /// Single-cell updates after the sweeps that gave back a lower neighbour to cells a partly
  /// converged iterate had left without one (the discrete maximum principle); on the 9-point
  /// stencil, the cells the lift pass raised above a face neighbour.
  std::size_t repairs = 0;
};

/// Solves u - eps^2 div(sigma grad u) = 0, u = 1 at the goals, zero flux through faces of zero
/// conductance, on any nx x ny x nz grid: `faces` gives the face conductances sigma in the
/// StencilSystem layout (east / north / up; its diag_extra and unknown are not read), spacing 1.
/// The unknown is v = -eps ln u, never u, which spans hundreds of orders of magnitude and
/// underflows (u(start) = exp(-D / eps)). Per cell the discrete equation reads
///   v_c = eps ln(S_c + 1 / eps^2) - eps ln sum_n sigma_cn exp(-v_n / eps),  S_c = sum_n sigma_cn,
/// a soft-min Bellman equation (Todorov's linearly solvable MDP). First pass: Dijkstra order from
/// the goals, each cell solving its equation with the accepted neighbours known and the others
/// extrapolated linearly; then log-sum-exp Gauss-Seidel sweeps in memory order, forwards and
/// backwards in turn, and last single-cell updates wherever a cell has no lower neighbour
/// (count_local_minima is 0 on return unless that ran out of its budget). O(N log N) + O(N) per
/// sweep.
/// Every sweep is exactly a linear Gauss-Seidel sweep on u, written in logs. Error(kCancelled)
/// if control.stop is requested; kUsage for eps <= 0.
ScreenedField solve_screened(const StencilSystem& faces, std::span<const std::size_t> goals,
                             const ScreenedOptions& options = {}, const SolveControl& control = {});

/// Whether every non-goal cell with a finite v has a face neighbour (positive conductance) with
/// a strictly lower v: the discrete maximum principle, i.e. no local minimum to get stuck in.
/// Returns the number of cells that break it.
std::size_t count_local_minima(const StencilSystem& faces, std::span<const double> v,
                               std::span<const std::size_t> goals);

/// The steering potential of objective kRisk (PotentialOptions::objective): v = -eps ln u with
/// sigma = P^2 (cost density 1 / P, eq. 5), in metres of risk, 0 at the goal. The result fits
/// the tracer and policy as any start-free setting does (start = (-1, -1)): goal kSink, cells
/// connected to it kActive, other P > 0 cells kExcluded, P = 0 kForbidden; forbidden and excluded
/// cells hold the largest finite v. options.epsilon_cells (0 = the default) sets eps; gamma,
/// floor and setting must keep their defaults (Error kUsage), the solver name is not used.
/// options.risk_faces picks the face conductances (P^2 harmonic mean, or fitted_risk_faces).
/// Validates P (kInvalidMap) and the goal (kInvalidProblem); kNotConverged if the sweeps end with
/// a local minimum left. The same code on a map (5-point stencil, or 9-point with kFitted9) and
/// in a volume (7-point).
template <int D>
BasicPotential<D> solve_screened_potential(const Fitness<D>& p, Index<D> goal,
                                           const PotentialOptions& options = {},
                                           const SolveControl& control = {});

/// The smallest conductance fitted_risk_conductance returns: a face of cost above about
/// eps (ln(h^2 / eps^2) + 575) cells (P below about 1 / (575 eps) on both sides) is kept open
/// at this conductance instead of underflowing to 0, so that it under-costs such a face but
/// never cuts the cell off the goal.
inline constexpr double kMinFittedConductance = 1e-250;

/// The exponentially fitted conductance of a face of cost c (cells of risk) at screening length
/// eps (cells), spacing 1: (1 / eps^2) / (2 (cosh(c / eps) - 1)), at least kMinFittedConductance.
/// With it the screened equation on a uniform row of cells has the exact solution u = e^{-x c /
/// eps}: v = -eps ln u grows by exactly c per face, for any eps. Tends to 1 / c^2 (= P^2 on
/// uniform P) as c / eps -> 0.
double fitted_risk_conductance(double cost_cells, double epsilon_cells);

/// The faces of RiskFaces::kFitted in the FaceConductances layout: per face the fitted
/// conductance of the evaluator's cost of the face, c = (1 / P_a + 1 / P_b) / 2 cells; 0 where
/// either cell has P = 0 and on the grid's last slice. Generic over D.
template <int D>
FaceConductances fitted_risk_faces(const Fitness<D>& p, double epsilon_cells);

/// The diagonal coupling of RiskFaces::kFitted9 for a diagonal of cost c per unit length (cells
/// of risk per cell of length; the move itself costs sqrt 2 c), with the axis faces taking
/// fitted_risk_conductance(c) less twice this on uniform P: then plane waves along the axes and
/// along the diagonals both decay at exactly the cost, for any eps. Tends to the isotropic
/// 9-point weights (2/3 and 1/6 of P^2) as c / eps -> 0 and to e^{-sqrt 2 c / eps} / eps^2 as
/// c / eps grows. At least kMinFittedConductance.
double fitted_diagonal_conductance(double cost_cells, double epsilon_cells);

/// The faces of RiskFaces::kFitted9 on a map: `axis` in the FaceConductances layout, the
/// diagonals in ScreenedOptions' northeast / northwest layout.
struct NinePointFaces {
  FaceConductances axis;
  std::vector<double> northeast;
  std::vector<double> northwest;
};

/// A diagonal is open where the four cells of its 2 x 2 block all have P > 0 (no corner
/// cutting), with the cost (1 / P_a + 1 / P_b) / 2 of its two end cells. An axis face takes
/// fitted_risk_conductance of its cost less half of each open diagonal of the two blocks beside
/// it (so that a one-cell corridor, whose blocks are closed, is costed as a row), at least a
/// third of it (a positive stencil where P is steep).
NinePointFaces fitted_nine_point_faces(const FitnessMap& p, double epsilon_cells);

/// Error(kUsage) unless options fit objective kRisk (gamma 1, floor 0, setting kNeumann,
/// epsilon_cells 0 or in (0, 1000]).
void check_risk_options(const PotentialOptions& options);

}  // namespace ghpf
