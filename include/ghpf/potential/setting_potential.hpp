// SPDX-License-Identifier: Apache-2.0
// The start-free HPF settings of Fig. 7: one solve gives a policy towards the goal from every
// admissible cell (docs/settings.md).
#pragma once

#include <cstddef>
#include <type_traits>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"

namespace ghpf {

/// Largest number of unknowns the biharmonic setting accepts (512^2, which converges in about
/// 660 iterations; 1024^2 did not reach 1e-10 in 2000: docs/settings.md). Larger maps are
/// Error(kTooLarge) before anything is solved.
inline constexpr std::size_t kBiharmonicMaxUnknowns = std::size_t{1} << 18;

/// Solves `options.setting` (kNeumannInflow, kDirichlet or kBiharmonic) towards `goal`. The
/// unknowns are the cells with P > 0 (after the floor) connected to the goal through faces of
/// positive conductance; the others hold V = 1 (kForbidden, kExcluded), the goal V = 0 (kSink).
/// There is no source: Potential::start is all -1. The second-order settings keep V in
/// [0, 1] (discrete maximum principle; neumann-inflow is scaled so that its largest value is 1);
/// the biharmonic one has no maximum principle and may overshoot 1 a little (by 0.5% on the
/// map of docs/settings.md).
///
/// kNeumannInflow and kDirichlet assemble the 5-point (7-point) operator of eq. (10) and solve
/// it with options.solver, on maps and volumes alike; kBiharmonic solves the 13-point system
/// with flexible CG preconditioned by two multigrid cycles of the 5-point Laplacian (only
/// options.solver = "mg"), on maps only: its clamped-plate stencil is written for 2D, and at
/// kBiharmonicMaxUnknowns a volume would be 64^3 voxels, too small to be worth a 25-point one.
///
/// Errors: kInvalidMap (P), kUsage (kNeumann, which needs a start; a floor outside [0, 1]; a
/// solver the biharmonic setting does not use; the biharmonic setting in a volume),
/// kInvalidProblem (goal outside or forbidden;
/// neumann-inflow on a map with no admissible cell on its edge), kNoPath (a goal sealed in one
/// cell), kTooLarge (biharmonic above kBiharmonicMaxUnknowns), kNotConverged, kCancelled.
///
/// `warm_start`, if it matches the grid, is the dirichlet setting's initial guess (clamped to
/// [0, 1]), as in solve_potential; the other settings start from 0 (neumann-inflow's V is
/// rescaled after its solve, the biharmonic and risk fields have solvers of their own).
template <int D>
BasicPotential<D> solve_goal_potential(
    const Fitness<D>& p, Index<D> goal, const PotentialOptions& options,
    const SolveControl& control = {},
    const std::type_identity_t<Field<double, D>>* warm_start = nullptr);

}  // namespace ghpf
