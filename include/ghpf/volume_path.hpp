// SPDX-License-Identifier: Apache-2.0
// Tracing dx/ds = u / |u| (eq. 7, 11) through a volume, with the guarantees of the 2D tracer.
#pragma once

#include <vector>

#include "ghpf/path.hpp"
#include "ghpf/volume.hpp"
#include "ghpf/volume_policy.hpp"
#include "ghpf/volume_potential.hpp"

namespace ghpf {

/// A traced path in world metres, first point the start, last point the goal.
struct VolumePath {
  std::vector<Vec3> points;
  bool reached_goal = false;
  int rk4_steps = 0;       ///< continuous steps on the interpolated policy
  int slide_steps = 0;     ///< of those, steps along one axis past an obstacle edge or corner
  int fallback_steps = 0;  ///< voxel-to-voxel steps of the descent fallback
};

/// Follows the policy from `start` to `goal` (world metres). Guarantees, for every start in an
/// admissible voxel: the path never enters a voxel that is not admissible (each step is checked
/// by an exact voxel walk of its segment, and a segment through an edge or a corner needs every
/// voxel around it), and it reaches the goal. Where the RK4 trace stalls it falls back to a
/// descent search on the voxel graph (26-connected, a move only when every voxel of its
/// bounding box is admissible), ordered by the highest V on the way and then by length, which
/// ends in a voxel below every V seen so far and so cannot stall. Options as in 2D
/// (TraceOptions, in voxels). Throws Error(kInvalidProblem) if start is not admissible.
VolumePath trace_path(const VolumePotential& potential, const VolumePolicy& policy, Vec3 start,
                      Vec3 goal, const TraceOptions& options = {});

}  // namespace ghpf
