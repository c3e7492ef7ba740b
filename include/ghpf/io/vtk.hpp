// SPDX-License-Identifier: Apache-2.0
// VTK legacy image data (`.vtk`, DATASET STRUCTURED_POINTS) for volumes: maps in, fields out
// for ParaView (docs/formats.md).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

/// One array of voxel (cell) data to write: `components` 1 (SCALARS) or 3 (VECTORS), its values
/// asked for voxel by voxel in the volume's order, so that no copy of the field is needed.
struct VtkCellArray {
  std::string name;
  int components = 1;
  std::function<void(std::size_t voxel, double* out)> value;
};

/// Writes `# vtk DataFile Version 3.0`, BINARY, STRUCTURED_POINTS with DIMENSIONS nx+1 ny+1 nz+1
/// (points at voxel corners), ORIGIN the volume's corner, SPACING the resolution, then the
/// arrays as CELL_DATA in big-endian float64. Atomic.
void write_vtk_volume(const std::filesystem::path& path, const VolumeGeometry& geometry,
                      const std::vector<VtkCellArray>& arrays, const std::string& title);

/// Reads a volume's P from a legacy VTK STRUCTURED_POINTS file, ASCII or BINARY: the array named
/// `P`, else the first one-component SCALARS array. CELL_DATA (DIMENSIONS = voxels + 1 per
/// axis, ORIGIN the corner) and POINT_DATA (one voxel per point, ORIGIN the first voxel's
/// centre) are both accepted. Types: unsigned_char, char, unsigned_short, short, unsigned_int,
/// int, float, double. The spacing must be the same on all three axes (cubic voxels).
/// Error(kFormat) naming the file for anything else; sizes are checked (check_volume_size)
/// before allocating.
FitnessVolume read_vtk_fitness(const std::filesystem::path& path);

}  // namespace ghpf::io
