// SPDX-License-Identifier: Apache-2.0
#include "ghpf/volume.hpp"

#include <sstream>
#include <string>

#include "ghpf/error.hpp"

namespace ghpf {

std::optional<VoxelIndex> VolumeGeometry::voxel_at_grid(Vec3 g) const {
  // Written so that NaN fails every comparison and lands outside.
  if (!(g.x >= 0.0 && g.y >= 0.0 && g.z >= 0.0 && g.x <= nx && g.y <= ny && g.z <= nz)) {
    return std::nullopt;
  }
  // A point exactly on an upper face of the volume belongs to the last voxel.
  return VoxelIndex{std::min(static_cast<int>(std::floor(g.x)), nx - 1),
                    std::min(static_cast<int>(std::floor(g.y)), ny - 1),
                    std::min(static_cast<int>(std::floor(g.z)), nz - 1)};
}

void validate_fitness(const FitnessVolume& p, std::string_view source) {
  const VolumeGeometry& g = p.geometry();
  if (p.size() != g.voxel_count() || g.nx <= 0 || g.ny <= 0 || g.nz <= 0) {
    throw Error(ErrorCode::kFormat, std::string(source) + ": empty volume or size mismatch");
  }
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution)) {
    throw Error(ErrorCode::kInvalidMap,
                std::string(source) + ": resolution must be a positive number");
  }
  if (!std::isfinite(g.origin.x) || !std::isfinite(g.origin.y) || !std::isfinite(g.origin.z)) {
    throw Error(ErrorCode::kInvalidMap, std::string(source) + ": origin must be finite");
  }
  const std::vector<double>& values = p.storage();
  for (std::size_t n = 0; n < values.size(); ++n) {
    const double v = values[n];
    if (v >= 0.0 && v <= 1.0) continue;  // false for NaN
    const char* problem = std::isnan(v)   ? "is NaN"
                          : std::isinf(v) ? "is infinite"
                          : v < 0.0       ? "is negative"
                                          : "is greater than 1";
    const VoxelIndex c = g.voxel_of_index(n);
    std::ostringstream msg;
    msg << source << ": P at voxel (" << c.i << ", " << c.j << ", " << c.k << ") " << problem
        << " (" << v << "); P must lie in [0, 1]";
    throw Error(ErrorCode::kInvalidMap, msg.str());
  }
}

}  // namespace ghpf
