// SPDX-License-Identifier: Apache-2.0
// The start-free HPF settings of Fig. 7: one solve gives a policy towards the goal from every
// admissible cell (docs/settings.md).
#pragma once

#include <cstddef>

#include "ghpf/grid.hpp"
#include "ghpf/potential.hpp"
#include "ghpf/solver.hpp"

namespace ghpf {

/// Largest number of unknowns the biharmonic setting accepts (512^2, which converges in about
/// 660 iterations; 1024^2 did not reach 1e-10 in 2000: docs/settings.md). Larger maps are
/// Error(kTooLarge) before anything is solved.
inline constexpr std::size_t kBiharmonicMaxUnknowns = std::size_t{1} << 18;

/// Solves `options.setting` (kNeumannInflow, kDirichlet or kBiharmonic) towards `goal`. The
/// unknowns are the cells with P > 0 (after the floor) connected to the goal through faces of
/// positive conductance; the others hold V = 1 (kForbidden, kExcluded), the goal V = 0 (kSink).
/// There is no source: Potential::start is (-1, -1). The second-order settings keep V in
/// [0, 1] (discrete maximum principle; neumann-inflow is scaled so that its largest value is 1);
/// the biharmonic one has no maximum principle and may overshoot 1 a little (by 0.5% on the
/// map of docs/settings.md).
///
/// kNeumannInflow and kDirichlet assemble the 5-point operator of eq. (10) and solve it with
/// options.solver; kBiharmonic solves the 13-point system with flexible CG preconditioned by
/// two multigrid cycles of the 5-point Laplacian (only options.solver = "mg").
///
/// Errors: kInvalidMap (P), kUsage (kNeumann, which needs a start; a floor outside [0, 1]; a
/// solver the biharmonic setting does not use), kInvalidProblem (goal outside or forbidden;
/// neumann-inflow on a map with no admissible cell on its edge), kNoPath (a goal sealed in one
/// cell), kTooLarge (biharmonic above kBiharmonicMaxUnknowns), kNotConverged, kCancelled.
Potential solve_goal_potential(const FitnessMap& p, CellIndex goal, const PotentialOptions& options,
                               const SolveControl& control = {});

}  // namespace ghpf
