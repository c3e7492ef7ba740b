// SPDX-License-Identifier: Apache-2.0
// The gamma-harmonic potential: div(P grad V) = 0, V(start) = 1, V(goal) = 0 (eq. 10).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ghpf/grid.hpp"
#include "ghpf/hpf_setting.hpp"
#include "ghpf/solver.hpp"
#include "ghpf/stencil.hpp"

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
FitnessMap conductivity(const FitnessMap& p, double gamma, double floor);

/// Face conductances of the GHPF operator: harmonic mean of the two cells' P (0 if either is 0),
/// so no current crosses into a P = 0 cell (Prop. 1 in the discrete setting).
struct FaceConductances {
  std::vector<double> east;   ///< face (i, j)-(i+1, j); 0 on the last column
  std::vector<double> north;  ///< face (i, j)-(i, j+1); 0 on the last row
};
FaceConductances face_conductances(const FitnessMap& p);

/// The solved field with everything needed to trace and score it.
struct Potential {
  Field<double> v;         ///< V per cell; 1 in forbidden and excluded cells
  Field<CellState> state;  ///< role of each cell
  FaceConductances faces;  ///< of the conductivity actually solved (gamma and floor applied)
  CellIndex start{};       ///< the source cell; (-1, -1) in the start-free settings (no source)
  CellIndex goal{};
  HpfSetting setting = HpfSetting::kNeumann;  ///< the problem V solves
  std::size_t forbidden_cells = 0;
  std::size_t excluded_cells = 0;
  std::size_t unknowns = 0;
  SolveReport report;
};

/// Assembles and solves eq. (10), with sigma = conductivity(P, gamma, floor) in place of P, with
/// zero flux through the map edge. Validates P (Error kInvalidMap), the options (kUsage: also a
/// setting other than kNeumann), start and goal (kInvalidProblem: outside, forbidden, equal) and
/// connectivity (kNoPath). `warm_start`, if it matches the grid, is the initial guess.
Potential solve_potential(const FitnessMap& p, CellIndex start, CellIndex goal,
                          const PotentialOptions& options = {}, const SolveControl& control = {},
                          const Field<double>* warm_start = nullptr);

/// The linear system solve_potential assembles, with its right-hand side (for tests and tools).
struct AssembledSystem {
  StencilSystem system;
  std::vector<double> rhs;
};
AssembledSystem assemble_system(const FaceConductances& faces, const Field<CellState>& state);

/// Dirichlet energy of eq. (35) in discrete form: sum over faces of g_f (V_a - V_b)^2 between
/// admissible cells. The solution of eq. (10) minimises it over fields with the same V(start),
/// V(goal).
double dirichlet_energy(const FaceConductances& faces, const Field<CellState>& state,
                        const Field<double>& v);

}  // namespace ghpf
