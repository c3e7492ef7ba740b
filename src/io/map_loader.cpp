// SPDX-License-Identifier: Apache-2.0
// One entry point from any supported map file to a validated P.
#include "ghpf/io/map_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "ghpf/grid/validate.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/io/nav2_map.hpp"
#include "ghpf/io/npy.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

MapFormat format_from_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return MapFormat::kNav2Yaml;
  if (ext == ".pgm" || ext == ".png") return MapFormat::kImage;
  if (ext == ".map") return MapFormat::kMovingAi;
  if (ext == ".npy") return MapFormat::kNpy;
  detail::fail(ErrorCode::kUsage, path,
               "cannot tell the map format from the extension '" + ext +
                   "' (expected .yaml, .yml, .pgm, .png, .map or .npy)");
}

void check_options(const fs::path& path, const MapLoadOptions& options) {
  if (!(options.unknown_fitness >= 0.0 && options.unknown_fitness <= 1.0)) {
    detail::fail(ErrorCode::kUsage, path, "unknown_fitness must lie in [0, 1]");
  }
  if (options.resolution && !(*options.resolution > 0.0 && std::isfinite(*options.resolution))) {
    detail::fail(ErrorCode::kUsage, path, "the resolution override must be a positive number");
  }
  if (options.origin && !(std::isfinite(options.origin->x) && std::isfinite(options.origin->y))) {
    detail::fail(ErrorCode::kUsage, path, "the origin override must be finite");
  }
}

}  // namespace

LoadedMap load_map(const fs::path& path, const MapLoadOptions& options) {
  check_options(path, options);
  const MapFormat format =
      options.format == MapFormat::kAuto ? format_from_extension(path) : options.format;
  LoadedMap loaded;
  switch (format) {
    case MapFormat::kNav2Yaml: {
      // The YAML places the map; resolution/origin overrides do not apply to nav2 maps.
      const Nav2MapInfo info = read_nav2_yaml(path);
      loaded.fitness = occupancy_to_fitness(load_nav2_occupancy(info), options.unknown_fitness);
      loaded.kind = "nav2";
      break;
    }
    case MapFormat::kImage:
      loaded.fitness = image_to_fitness(read_image(path), options.resolution.value_or(1.0),
                                        options.origin.value_or(Vec2{}));
      loaded.kind = "image";
      break;
    case MapFormat::kMovingAi:
      loaded.fitness = read_movingai_map(path);
      loaded.kind = "movingai";
      break;
    case MapFormat::kNpy: {
      loaded.fitness = read_npy_fitness(path);
      GridGeometry& g = loaded.fitness.geometry();
      if (options.resolution) g.resolution = *options.resolution;
      if (options.origin) g.origin = *options.origin;
      loaded.kind = "npy";
      break;
    }
    case MapFormat::kAuto:
      break;  // resolved above
  }
  validate_fitness(loaded.fitness, path.string());
  return loaded;
}

}  // namespace ghpf::io
