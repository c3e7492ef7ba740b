// SPDX-License-Identifier: Apache-2.0
// One entry point from any supported volume file to a validated P.
#include "ghpf/io/volume_loader.hpp"

#include "ghpf/grid/validate.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "file_extension.hpp"
#include "ghpf/io/movingai3d.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/vtk.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

using ghpf::io::detail::lower_extension;

VolumeFormat format_from_extension(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".3dmap") return VolumeFormat::kMovingAi3d;
  if (ext == ".vtk") return VolumeFormat::kVtk;
  if (ext == ".npy") return VolumeFormat::kNpy;
  detail::fail(ErrorCode::kUsage, path,
               "cannot tell the volume format from the extension '" + ext +
                   "' (expected .3dmap, .vtk or .npy)");
}

}  // namespace

VolumeFormat volume_format(const std::string& format_name) {
  if (format_name == "movingai3d") return VolumeFormat::kMovingAi3d;
  if (format_name == "npy") return VolumeFormat::kNpy;
  if (format_name == "vtk") return VolumeFormat::kVtk;
  return VolumeFormat::kAuto;
}

bool is_volume_map(const fs::path& path, const std::string& format_name) {
  if (format_name == "movingai3d" || format_name == "vtk") return true;
  if (format_name != "auto" && format_name != "npy") return false;
  const std::string ext = lower_extension(path);
  if (format_name == "auto" && (ext == ".3dmap" || ext == ".vtk")) return true;
  if (format_name == "npy" || ext == ".npy") {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;  // the 2D reader says what is wrong
    // A malformed header is the file's error (exit 4), said now: falling back to the 2D reader
    // would blame a 3-D --start-cell on the command line instead. Only the header is read, so a
    // truncated volume is still a volume, and its reader says it is truncated.
    return npy_dimensions(path) == 3;
  }
  return false;
}

LoadedVolume load_volume(const fs::path& path, const VolumeLoadOptions& options) {
  if (options.resolution && !(*options.resolution > 0.0 && std::isfinite(*options.resolution))) {
    detail::fail(ErrorCode::kUsage, path, "the resolution override must be a positive number");
  }
  if (options.origin && !(std::isfinite(options.origin->x) && std::isfinite(options.origin->y) &&
                          std::isfinite(options.origin->z))) {
    detail::fail(ErrorCode::kUsage, path, "the origin override must be finite");
  }
  const VolumeFormat format =
      options.format == VolumeFormat::kAuto ? format_from_extension(path) : options.format;
  LoadedVolume loaded;
  switch (format) {
    case VolumeFormat::kMovingAi3d:
      loaded.fitness = read_movingai_3dmap(path);
      loaded.kind = "movingai3d";
      break;
    case VolumeFormat::kNpy:
      loaded.fitness = read_npy_fitness_volume(path);
      loaded.kind = "npy";
      break;
    case VolumeFormat::kVtk:
      loaded.fitness = read_vtk_fitness(path);
      loaded.kind = "vtk";
      break;
    case VolumeFormat::kAuto:
      break;  // resolved above
  }
  if (loaded.kind != "movingai3d") {
    VolumeGeometry& g = loaded.fitness.geometry();
    if (options.resolution) g.resolution = *options.resolution;
    if (options.origin) g.origin = *options.origin;
  }
  validate_fitness(loaded.fitness, path.string());
  return loaded;
}

}  // namespace ghpf::io
