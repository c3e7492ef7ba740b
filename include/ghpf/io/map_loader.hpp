// SPDX-License-Identifier: Apache-2.0
// One entry point from a map file of any supported kind to P.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

enum class MapFormat { kAuto, kNav2Yaml, kImage, kMovingAi, kNpy };

struct MapLoadOptions {
  MapFormat format = MapFormat::kAuto;  ///< kAuto: by extension (.yaml/.yml, .pgm/.png, .map, .npy)
  double unknown_fitness = 0.5;         ///< P of nav2 "unknown" cells
  std::optional<double> resolution;     ///< override for images and .npy (metres per cell)
  std::optional<Vec2> origin;           ///< override for images and .npy (metres)
};

struct LoadedMap {
  FitnessMap fitness;
  std::string kind;  ///< "nav2", "image", "movingai", "npy"
};

/// Loads and validates (validate_fitness) a map. Errors name the file.
LoadedMap load_map(const std::filesystem::path& path, const MapLoadOptions& options = {});

}  // namespace ghpf::io
