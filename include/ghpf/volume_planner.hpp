// SPDX-License-Identifier: Apache-2.0
// One call from a volume, a start and a goal to the field, the path and its scores.
#pragma once

#include "ghpf/planner.hpp"
#include "ghpf/volume.hpp"
#include "ghpf/volume_metrics.hpp"
#include "ghpf/volume_path.hpp"
#include "ghpf/volume_policy.hpp"
#include "ghpf/volume_potential.hpp"

namespace ghpf {

struct VolumePlanResult {
  VolumePotential potential;
  VolumePath path;
  PathMetrics metrics;
  PlanTimes times;
};

/// The voxel of a world point, or Error(kInvalidProblem) naming `what` if it lies outside.
VoxelIndex locate(const VolumeGeometry& geometry, Vec3 point, const char* what);

/// Plans from world points (metres): solve eq. (10), trace eq. (11), score (eq. 5).
VolumePlanResult plan(const FitnessVolume& p, Vec3 start, Vec3 goal,
                      const PlanOptions& options = {}, const SolveControl& control = {});

}  // namespace ghpf
