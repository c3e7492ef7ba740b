// SPDX-License-Identifier: Apache-2.0
// One entry point from a volume file of any supported kind to P.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

enum class VolumeFormat { kAuto, kMovingAi3d, kNpy, kVtk };

struct VolumeLoadOptions {
  VolumeFormat format = VolumeFormat::kAuto;  ///< kAuto: .3dmap, .vtk, .npy by extension
  std::optional<double> resolution;           ///< override for .npy and VTK (metres per voxel)
  std::optional<Vec3> origin;                 ///< override for .npy and VTK (metres)
};

struct LoadedVolume {
  FitnessVolume fitness;
  std::string kind;  ///< "movingai3d", "npy", "vtk"
};

/// Whether `path` holds a volume: a `.3dmap` or `.vtk` file, or an `.npy` whose header says 3
/// dimensions (read from the header alone). `format_name` is the `--map-format` value: "auto"
/// decides by the file, "movingai3d" and "vtk" are volumes, anything else is not, except "npy",
/// which looks at the header.
bool is_volume_map(const std::filesystem::path& path, const std::string& format_name);

/// The format named by `--map-format` ("auto", "movingai3d", "npy", "vtk").
VolumeFormat volume_format(const std::string& format_name);

/// Loads and validates (validate_fitness) a volume. Errors name the file.
LoadedVolume load_volume(const std::filesystem::path& path, const VolumeLoadOptions& options = {});

}  // namespace ghpf::io
