// SPDX-License-Identifier: Apache-2.0
// Internal: reading the "<file>.npy.json" sidecar that places a grid in the world.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io::detail {

struct GridPlacement {
  double resolution = 1.0;
  Vec2 origin{};
};

/// The sidecar of `npy` if one exists, checked: schema "ghpf.grid/1", a positive resolution, a
/// two-number origin and, when given, a shape equal to `shape`. nullopt when there is no sidecar;
/// Error(kFormat) naming the sidecar for a malformed one.
std::optional<GridPlacement> read_grid_sidecar(const std::filesystem::path& npy,
                                               const std::vector<std::size_t>& shape);

struct VolumePlacement {
  double resolution = 1.0;
  Vec3 origin{};
};

/// The same for an (nz, ny, nx) volume: the origin is [x, y, z].
std::optional<VolumePlacement> read_volume_sidecar(const std::filesystem::path& npy,
                                                   const std::vector<std::size_t>& shape);

}  // namespace ghpf::io::detail
