// SPDX-License-Identifier: Apache-2.0
// Scores of a path through a volume: the 3D counterpart of metrics.hpp.
#pragma once

#include <span>

#include "ghpf/metrics.hpp"
#include "ghpf/volume.hpp"

namespace ghpf {

/// Scores a polyline in world metres against the volume P, as evaluate_path does in 2D: length,
/// risk (eq. 5, exact: each segment is cut at voxel faces, P being constant per voxel; inf
/// through P = 0), the smallest P crossed, total turning (the angle between consecutive
/// segments, radians) and the largest turning angle per mean adjacent segment length (1/m).
/// Points outside the volume count as P = 0.
PathMetrics evaluate_path(const FitnessVolume& p, std::span<const Vec3> path);

}  // namespace ghpf
