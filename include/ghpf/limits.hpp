// SPDX-License-Identifier: Apache-2.0
// Refusing grids that cannot fit before anything is allocated.
#pragma once

#include <cstdint>
#include <string_view>

namespace ghpf {

/// Bytes of working memory a 2D plan needs per cell (map, potential, faces, solver hierarchy,
/// policy), used to refuse maps before allocating. Measured peak: 163 bytes per cell for a
/// 2048^2 white-noise plan (every cell an unknown) with the mg solver, the map read as a
/// float64 .npy (docs/solver.md, "Measurements"); this adds a 20 % margin.
inline constexpr std::uint64_t kPlanBytesPerCell = 200;

/// Physical memory of this machine in bytes (0 if unknown).
std::uint64_t physical_memory_bytes();

/// Largest number of cells ghpf accepts for a 2D plan on this machine.
std::uint64_t max_plan_cells();

/// Throws Error(kTooLarge) if an nx x ny grid (read from `what`, e.g. a file name) cannot be
/// planned in memory, and Error(kFormat) if a dimension is zero or negative.
void check_grid_size(std::int64_t nx, std::int64_t ny, std::string_view what);

/// No deflate stream inflates to more than 1032 times its own length (a run of 258 bytes coded in
/// 2 bits; zlib's technical notes give the same bound). A PNG whose image data (its IDAT
/// chunks) is too short to inflate to the rows its header declares is refused from its chunk
/// lengths, before any row is allocated: a 165-byte PNG declaring 11000 x 11000 16-bit RGBA
/// pixels, under the cell limit of a 24 GiB machine, made ghpf take 965 MB before libpng found
/// the data missing (issue 14).
inline constexpr std::uint64_t kMaxInflateRatio = 1032;

/// Bytes of working memory a volume plan needs per voxel at its peak (the mg solve: P, states,
/// the 7-point system, the solution and the solver's vectors and hierarchy), used to refuse
/// volumes before allocating. Measured peak resident memory of `ghpf plan` with the default `mg`
/// (structured single-precision finest level), 2026-12-16 (docs/solver.md, "Volumes"): 148 bytes
/// per voxel for an open 200^3 box, 155 for an open 128^3 box (the process's few MB of code and
/// libraries weigh more there), 152 for 128^3 with 14 % of it blocked, 139 (12.4 GB) for the
/// whole 89.1M-voxel Warframe map A1; the float x of the mixed-precision finest level (issue 20)
/// adds 4 bytes: 160 for the open 128^3 box, 2026-12-17. 170 is the largest figure plus 6 % for
/// allocator slack and the variation between volumes. The outputs come after the solve has freed
/// its arrays and need less (`--policy U.npy`: P, V, states and the 24-byte vectors, 41 bytes per
/// voxel). It is sized for `mg`; the other solvers were not measured.
inline constexpr std::uint64_t kVolumePlanBytesPerVoxel = 170;

/// Largest number of voxels ghpf accepts for a volume plan on this machine.
std::uint64_t max_plan_voxels();

/// Throws Error(kTooLarge) if an nx x ny x nz volume (read from `what`) cannot be planned in
/// memory, and Error(kFormat) if a dimension is zero or negative.
void check_volume_size(std::int64_t nx, std::int64_t ny, std::int64_t nz, std::string_view what);

}  // namespace ghpf
