// SPDX-License-Identifier: Apache-2.0
// Internal header: the fallback of the volume tracer, a descent search on the voxel graph.
#pragma once

#include <cstddef>
#include <vector>

#include "ghpf/volume_potential.hpp"

namespace ghpf::detail {

/// True if the straight move from voxel `from` to its 26-neighbour `to` stays inside admissible
/// voxels: every voxel of the move's bounding box is admissible (MovingAI's 3D rule), so the
/// move cuts no edge or corner of a wall.
bool move_is_clear(const VolumePotential& potential, VoxelIndex from, VoxelIndex to);

/// The voxels after `from` of a path to the first voxel with V < `below` (or to the goal when
/// `to_goal`), found by a Dijkstra from `from` ordered by (max V on the way, length) over
/// clear 26-neighbour moves. By the discrete maximum principle every admissible voxel has such a
/// path (the goal has V = 0), along the lowest ridge of V; on a plateau (flat V in a dead end)
/// it is the shortest way out. Only the voxels the search reaches are stored.
std::vector<VoxelIndex> descent_path(const VolumePotential& potential, VoxelIndex from,
                                     double below, bool to_goal);

}  // namespace ghpf::detail
