// SPDX-License-Identifier: Apache-2.0
// The map kinds of the solver table (issue 3): generated and real, at any side n.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::bench {

enum class TableKind { kUniform, kNoise, kObstaclesFloor, kObstaclesZero, kMaze, kTerrain };

std::string_view table_kind_name(TableKind kind);
std::optional<TableKind> parse_table_kind(std::string_view name);
std::vector<TableKind> all_table_kinds();

/// Where the real maps come from.
struct MapSources {
  std::filesystem::path maze;     ///< MovingAI mazes/maze512-1-0.map
  std::filesystem::path terrain;  ///< terrain/jacksboro_elevation_m.npy (metres, row 0 north)
};

struct TableProblem {
  FitnessMap p;
  CellIndex start;
  CellIndex goal;
};

/// An n x n problem of the kind. Start and goal are the cells with P > 0 nearest to (n/8, n/8)
/// and, among those connected to the start, nearest to (n - n/8 - 1, n - n/8 - 1).
///  - uniform: P = 1; noise: P = 0.01 + 0.99 U (paper Fig. 17);
///  - obstacles_1e-6 / obstacles_0: 30 % random cells with P = 1e-6 / exactly 0, else P = 1
///    (bench_maps.cpp, the same cells for both);
///  - maze: maze512-1-0 (one-cell corridors at 512) upscaled by repeating cells (nearest), its
///    lower-left corner for n < 512;
///  - terrain: the Jacksboro DEM resampled bilinearly to n x n over its own extent, P = 0.01 +
///    0.99 exp(-(slope / 0.25)^2): smooth, contrast 100.
TableProblem make_table_problem(TableKind kind, int n, const MapSources& sources);

/// Whether the kind exists as a volume (the generated ones; maze and terrain are 2D maps).
bool has_volume(TableKind kind);

struct VolumeProblem {
  FitnessVolume p;
  VoxelIndex start;
  VoxelIndex goal;
};

/// An n^3 volume of a generated kind, the 3D counterpart of make_table_problem: P per voxel drawn
/// as in 2D, start (n/8, n/8, n/8) and goal (n - n/8 - 1, ...) set to P = 1; for obstacles the
/// first seed whose start and goal are connected (through P > 0, the same voxels for 1e-6 and 0).
VolumeProblem make_volume_problem(TableKind kind, int n);

}  // namespace ghpf::bench
