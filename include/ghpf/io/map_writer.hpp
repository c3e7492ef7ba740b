// SPDX-License-Identifier: Apache-2.0
// Writing P maps in the formats ghpf reads back (docs/formats.md, "Map files written").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

/// The files write_fitness_map(path, ...) creates, by the extension of `path`:
///   .npy             the .npy and its sidecar .npy.json (exact: float64 P, placed);
///   .yaml / .yml     the nav2 map_server YAML and an 8-bit PGM beside it with the same stem;
///   .pgm / .png      an 8-bit grey image (brightness = P, north up; not placed);
/// Error(kUsage) naming the file for any other extension.
std::vector<std::filesystem::path> map_output_files(const std::filesystem::path& path);

/// Writes P (validated first: Error(kInvalidMap)), each file atomically; the YAML is written
/// after its image, so a YAML on disk always has its image. The 8-bit formats hold P in steps:
/// a plain image stores round(255 P) (ties to even); a nav2 map stores round(255 Q) with Q = P
/// rounded to 0.01, and its YAML (mode scale, negate 0, free_thresh 0, occupied_thresh 1) makes
/// nav2 read back occupancy 100 (1 - Q): P comes back as Q, the nearest 0.01. `comment` lines go
/// at the top of the YAML, each prefixed with "# ".
void write_fitness_map(const std::filesystem::path& path, const FitnessMap& p,
                       const std::vector<std::string>& comment = {});

}  // namespace ghpf::io
