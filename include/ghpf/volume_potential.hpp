// SPDX-License-Identifier: Apache-2.0
// The gamma-harmonic potential in a volume: div(P grad V) = 0 on voxels (eq. 10 in R^3).
#pragma once

#include <cstddef>
#include <vector>

#include "ghpf/potential.hpp"
#include "ghpf/solver.hpp"
#include "ghpf/stencil.hpp"
#include "ghpf/volume.hpp"

namespace ghpf {

/// The solved field of a volume. Cell states mean what they mean in 2D (CellState), with
/// 6-neighbour (face) connectivity.
struct VolumePotential {
  VolumeField<double> v;         ///< V per voxel; 1 in forbidden and excluded voxels
  VolumeField<CellState> state;  ///< role of each voxel
  VoxelIndex start{};
  VoxelIndex goal{};
  std::size_t forbidden_voxels = 0;
  std::size_t excluded_voxels = 0;
  std::size_t unknowns = 0;
  SolveReport report;
};

/// Face conductance of the 7-point operator: the harmonic mean of the two voxels' P after the
/// floor (0 if either is 0), as in 2D.
inline double volume_face_conductance(double pa, double pb, double floor) {
  pa = pa > floor ? pa : floor;
  pb = pb > floor ? pb : floor;
  return (pa > 0.0 && pb > 0.0) ? 2.0 * pa * pb / (pa + pb) : 0.0;
}

/// Roles of every voxel: forbidden (P = 0 after the floor), active where connected to `start`
/// through faces of positive conductance, excluded otherwise; then source and sink. Throws
/// kInvalidProblem for a start or goal outside the volume, forbidden or equal, and kNoPath when
/// the goal is not connected. Fills the counts of `out`.
void classify_voxels(const FitnessVolume& p, VoxelIndex start, VoxelIndex goal, double floor,
                     VolumePotential& out);

/// The 7-point system (StencilSystem with nz > 1) of eq. (10) and its right-hand side, built
/// from P (floor applied) and the roles.
AssembledSystem assemble_volume_system(const FitnessVolume& p, const VolumeField<CellState>& state,
                                       double floor);

/// Assembles and solves eq. (10) in the volume with zero flux through its faces. Validates P
/// (kInvalidMap), start and goal (kInvalidProblem) and connectivity (kNoPath); a solve that does
/// not converge is kNotConverged. The system is freed before returning: the result holds V and
/// the states only (9 bytes per voxel).
VolumePotential solve_potential(const FitnessVolume& p, VoxelIndex start, VoxelIndex goal,
                                const PotentialOptions& options = {},
                                const SolveControl& control = {});

/// Discrete Dirichlet energy (eq. 35): sum over faces between admissible voxels of
/// g_f (V_a - V_b)^2.
double dirichlet_energy(const FitnessVolume& p, const VolumePotential& potential,
                        double floor = 0.0);

}  // namespace ghpf
