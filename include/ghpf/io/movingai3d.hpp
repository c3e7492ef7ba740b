// SPDX-License-Identifier: Apache-2.0
// MovingAI 3D voxel benchmark maps (.3dmap) and scenarios (.3dscen) (Brewer & Sturtevant 2018).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

/// Reads a `.3dmap`: the header `voxel X Y Z`, then one blocked voxel `x y z` per line. Listed
/// voxels get P = 0, all others P = 1. The file's voxel (x, y, z) is ghpf voxel (i, j, k) =
/// (x, y, z), no axis flipped (docs/formats.md); 1 m voxels, origin (0, 0, 0).
FitnessVolume read_movingai_3dmap(const std::filesystem::path& path);

/// One problem of a `.3dscen` file: start and goal voxels in the map's own axes, the
/// 26-connected optimal length and the file's last column (optimal length over the heuristic).
struct VolumeScenarioEntry {
  VoxelIndex start{};
  VoxelIndex goal{};
  double optimal_length = 0.0;
  double ratio = 0.0;
  long line = 0;  ///< line of the file, for messages
};

struct VolumeScenario {
  std::string map;  ///< the map file named on line 2
  std::vector<VolumeScenarioEntry> entries;
};

/// Reads `version 1`, the map name, then `sx sy sz gx gy gz optimal ratio` per line.
VolumeScenario read_movingai_3dscen(const std::filesystem::path& path);

}  // namespace ghpf::io
