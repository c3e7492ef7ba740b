// SPDX-License-Identifier: Apache-2.0
// Digital elevation models: an elevation .npy placed by a ghpf sidecar or by a geographic
// georeference (the Matplotlib-style JSON of ../shared/data/terrain).
#pragma once

#include <filesystem>
#include <optional>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

/// Elevations in metres, row 0 the SOUTH edge, on cells `dx` x `dy` metres (not always square).
struct Dem {
  Field<double> z;
  double dx = 1.0;
  double dy = 1.0;
  Vec2 origin{};  ///< world position of the south-west corner, metres
};

/// Reads a 2-D elevation .npy. With `georef`, a JSON with keys xmin, ymin, ymax, dx, dy
/// (degrees) and shape_rows_cols, whose array row 0 is the NORTH edge and whose "ymin" is the
/// latitude of that row (Matplotlib's naming): the cells become metres at the mean latitude
/// (WGS84 lengths of a degree), origin (0, 0) at the south-west corner. Without it, the .npy's
/// own ghpf sidecar (row 0 south, square cells) or `resolution` places it. Error(kFormat) for a
/// georeference that does not match the array.
Dem read_dem(const std::filesystem::path& npy, const std::optional<std::filesystem::path>& georef,
             std::optional<double> resolution);

}  // namespace ghpf::io
