// SPDX-License-Identifier: Apache-2.0
// The gamma-harmonic potential: div(P grad V) = 0, V(start) = 1, V(goal) = 0 (eq. 10), on a map
// (5-point operator) or a volume (7-point), from one code templated on the dimension D.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/hpf_setting.hpp"
#include "ghpf/solver/solver.hpp"
#include "ghpf/solver/stencil.hpp"

namespace ghpf {

/// Role of a cell in the solve.
enum class CellState : std::uint8_t {
  kForbidden = 0,  ///< P = 0 (after the floor): carries no current (Prop. 1)
  kExcluded = 1,   ///< P > 0 but not connected to start and goal through P > 0: left out
  kActive = 2,     ///< an unknown of the solve
  kSource = 3,     ///< the start cell, V = 1
  kSink = 4,       ///< the goal cell, V = 0
};

inline bool is_admissible(CellState s) {
  return s == CellState::kActive || s == CellState::kSource || s == CellState::kSink;
}

/// What the field is built to do (docs/conventions.md).
enum class Objective : std::uint8_t {
  /// The paper's gamma-harmonic field, eq. (10), in the chosen HpfSetting (the default).
  kHarmonic = 0,
  /// Low risk: the screened Poisson (Varadhan) field u - eps^2 div(P^2 grad u) = 0, u = 1 at the
  /// goal, steered on v = -eps ln u, which tends to the least risk (eq. 5) to the goal as eps
  /// and h / eps shrink (potential/screened_potential.hpp). Start-free: one solve serves every
  /// start.
  kRisk = 1,
};

/// "harmonic" / "risk".
std::string_view objective_name(Objective objective);

/// The face conductances of the risk objective's screened operator (screened_potential.hpp).
enum class RiskFaces : std::uint8_t {
  /// sigma = P^2, the harmonic mean of the two cells' per face (the default). Exact while
  /// eps P >> h; below that it under-costs the face (in 1D eps arccosh(1 + h^2 / (2 eps^2 P^2))
  /// instead of h / P), which is why eps stays at 3.5 cells.
  kMean = 0,
  /// Exponentially fitted (Il'in / Allen-Southwell): sigma = (h^2 / eps^2) / (2 (cosh(c / eps)
  /// - 1)) with c = h (1 / P_a + 1 / P_b) / 2 the evaluator's cost of the face, so that along a
  /// row of cells v grows by exactly c per face whatever eps P is. Tends to P^2 where eps P >> h.
  kFitted = 1,
  /// kFitted on the 9-point stencil (maps only; volumes: Error kUsage): diagonal couplings
  /// fitted with the axis faces so that plane waves along the axes and the diagonals both decay
  /// at exactly the cost (fitted_diagonal_conductance), which removes most of the 5-point
  /// stencil's grid bias at small eps.
  kFitted9 = 2,
};

/// "mean" / "fitted" / "fitted9".
std::string_view risk_faces_name(RiskFaces faces);

struct PotentialOptions {
  /// Sharper paths: the conductivity is sigma = P^gamma, gamma in [1, kMaxGamma]. gamma > 1
  /// concentrates the current in high-P channels (the 1/P risk of eq. 5 penalises low P more than
  /// the eq. 10 flux does). 1 (default) is eq. (10) as it stands. Applied before the floor.
  double gamma = 1.0;
  /// P (or P^gamma) is replaced by max(P, floor) before solving: a field inside forbidden regions
  /// (Fig. 9). 0 (default) keeps P = 0 cells forbidden and Prop. 1 exact.
  double floor = 0.0;
  std::string solver = "mg";  ///< see make_solver
  SolverParams solver_params{};
  /// The boundary value problem (Fig. 7). solve_potential solves kNeumann only; the start-free
  /// settings go through solve_goal_potential (setting_potential.hpp) or plan(). Last, so that
  /// aggregate initialisers written before it still compile.
  HpfSetting setting = HpfSetting::kNeumann;
  /// kRisk replaces eq. (10) with the screened field (needs gamma 1, floor 0, setting kNeumann:
  /// Error kUsage otherwise). Last, for the same reason as `setting`.
  Objective objective = Objective::kHarmonic;
  /// The screening length of kRisk, in cells; 0 = kDefaultRiskEpsilonCells (3.5).
  double epsilon_cells = 0.0;
  /// The face conductances of kRisk (RiskFaces). Last, for the same reason as `setting`.
  RiskFaces risk_faces = RiskFaces::kMean;
};

/// The largest gamma PotentialOptions accepts; beyond it P^gamma is 0 or 1 for any map that
/// matters, and the request is more likely a typo than a plan.
inline constexpr double kMaxGamma = 16.0;

/// With gamma > 1, a positive P^gamma below this is raised to it: cells with P > 0 stay
/// admissible (P^gamma > 0) and the single-precision multigrid levels stay in float range.
inline constexpr double kMinSharpenedConductivity = 1e-30;

/// The conductivity solve_potential uses: max(P^gamma, floor) per cell, P^gamma raised to
/// kMinSharpenedConductivity where P > 0 and gamma > 1. gamma = 1 and floor = 0 give P itself,
/// bit for bit. Error(kUsage) for gamma outside [1, kMaxGamma] (NaN included) or floor outside
/// [0, 1].
template <int D>
Fitness<D> conductivity(const Fitness<D>& p, double gamma, double floor);

/// Face conductances of the GHPF operator: harmonic mean of the two cells' P (0 if either is 0),
/// so no current crosses into a P = 0 cell (Prop. 1 in the discrete setting). Face c of an axis
/// joins cell c with its neighbour one step up that axis; 0 on the grid's last slice.
struct FaceConductances {
  std::vector<double> east;   ///< face (i, j, k)-(i+1, j, k)
  std::vector<double> north;  ///< face (i, j, k)-(i, j+1, k)
  std::vector<double> up;     ///< face (i, j, k)-(i, j, k+1); empty in 2D
  /// The faces along `axis` (0 east, 1 north, 2 up).
  const std::vector<double>& along(int axis) const {
    return axis == 0 ? east : (axis == 1 ? north : up);
  }
  std::vector<double>& along(int axis) { return axis == 0 ? east : (axis == 1 ? north : up); }
};
template <int D>
FaceConductances face_conductances(const Fitness<D>& p);

/// The solved field with everything needed to trace and score it, in D dimensions (Potential
/// on a map, VolumePotential in a volume).
template <int D>
struct BasicPotential {
  static constexpr int dim = D;
  Field<double, D> v;         ///< V per cell; 1 in forbidden and excluded cells
  Field<CellState, D> state;  ///< role of each cell (4- / 6-connected through faces)
  /// Of the conductivity actually solved (gamma and floor applied). Volumes do not keep them
  /// (24 bytes a voxel, freed before the solve to hold its peak memory): empty there.
  FaceConductances faces;
  Index<D> start{};  ///< the source cell; all -1 in the start-free settings (no source)
  Index<D> goal{};
  HpfSetting setting = HpfSetting::kNeumann;  ///< the problem V solves
  std::size_t forbidden_cells = 0;
  std::size_t excluded_cells = 0;
  std::size_t unknowns = 0;
  SolveReport report;
};
using Potential = BasicPotential<2>;
using VolumePotential = BasicPotential<3>;

/// Roles of every cell for eq. (10) from the conductivity sigma: forbidden (sigma = 0), active
/// where connected to `start` through faces of positive conductance, excluded otherwise; then
/// the source and the sink. Error(kInvalidProblem) for a start or goal outside, forbidden or
/// equal, kNoPath when the goal is not connected. Sets out.state, start, goal and the counts.
template <int D>
void classify_cells(const Fitness<D>& sigma, Index<D> start, Index<D> goal, BasicPotential<D>& out);

/// Assembles and solves eq. (10), with sigma = conductivity(P, gamma, floor) in place of P, with
/// zero flux through the map edge. Validates P (Error kInvalidMap), the options (kUsage: also a
/// setting other than kNeumann), start and goal (kInvalidProblem: outside, forbidden, equal) and
/// connectivity (kNoPath); a solve that does not converge is kNotConverged. `warm_start`, if it
/// matches the grid, is the initial guess (clamped to [0, 1]).
template <int D>
BasicPotential<D> solve_potential(
    const Fitness<D>& p, Index<D> start, Index<D> goal, const PotentialOptions& options = {},
    const SolveControl& control = {},
    const std::type_identity_t<Field<double, D>>* warm_start = nullptr);

/// The linear system solve_potential assembles, with its right-hand side (for tests and tools).
struct AssembledSystem {
  StencilSystem system;
  std::vector<double> rhs;
};
/// The 5-point (2D) or 7-point (3D) system of eq. (10) on the active cells, with the source and
/// sink moved to the diagonal and the right-hand side.
template <int D>
AssembledSystem assemble_system(const FaceConductances& faces, const Field<CellState, D>& state);

/// Dirichlet energy of eq. (35) in discrete form: sum over faces of g_f (V_a - V_b)^2 between
/// admissible cells. The solution of eq. (10) minimises it over fields with the same V(start),
/// V(goal).
template <int D>
double dirichlet_energy(const FaceConductances& faces, const Field<CellState, D>& state,
                        const Field<double, D>& v);
/// The same with the faces of conductivity(p, 1, floor) (for volumes, which keep no faces).
template <int D>
double dirichlet_energy(const Fitness<D>& p, const BasicPotential<D>& potential,
                        double floor = 0.0);

}  // namespace ghpf
