// SPDX-License-Identifier: Apache-2.0
// A box cut out of a volume around two voxels: planning a far-apart pair on a large map (the
// 89M-voxel MovingAI A1) on the voxels near them only. Used by `ghpf bench movingai3d --window`
// and the ghpf_bench_movingai3d harness.
#pragma once

#include "ghpf/grid/grid.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf {

/// A copy of part of a volume and where it lies in the whole.
struct VolumeWindow {
  FitnessVolume p;      ///< same resolution; origin moved so world points are unchanged
  VoxelIndex offset{};  ///< the whole volume's voxel of the window's voxel (0, 0, 0)
  /// The window's voxel of the whole volume's voxel `c` (which must lie inside the window).
  VoxelIndex local(VoxelIndex c) const { return {c.i - offset.i, c.j - offset.j, c.k - offset.k}; }
};

/// The bounding box of `a` and `b` grown by `margin` voxels on every side, clipped to the volume,
/// as its own volume. Voxels outside the volume are clipped away, so a window never adds a wall;
/// it may cut off a detour a path through the whole volume would take. `a` and `b` must lie in the
/// volume and margin >= 0 (Error kInvalidProblem / kUsage otherwise). O(window voxels).
VolumeWindow window_around(const FitnessVolume& p, VoxelIndex a, VoxelIndex b, int margin);

/// A plan between two voxels of a large volume and the size of the volume it was solved on.
struct VoxelPairPlan {
  VolumePlanResult result;  ///< in the whole volume's world frame (a window moves no point)
  std::size_t voxels = 0;   ///< voxels of the volume solved on: the window's, or all of p's
};

/// plan() from the centre of voxel `a` to that of `b`: on window_around(p, a, b, margin), or on
/// the whole of `p` (no copy) when margin < 0. The benchmark problems of a `.3dscen`. Errors are
/// plan()'s, with the whole volume's voxels in their messages: kInvalidProblem for a == b or a
/// forbidden end, kNoPath when the window (or the volume) holds no way from a to b.
VoxelPairPlan plan_voxel_pair(const FitnessVolume& p, VoxelIndex a, VoxelIndex b, int margin,
                              const PlanOptions& options = {}, const SolveControl& control = {});

}  // namespace ghpf
