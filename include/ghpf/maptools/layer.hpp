// SPDX-License-Identifier: Apache-2.0
// A map layer for the map tools: P per cell, with unknown cells kept apart (docs/maptools.md).
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

#include "ghpf/grid/grid.hpp"

namespace ghpf::maptools {

/// P in [0, 1] per cell, or NaN where the cell is unknown (nav2 occupancy -1, costmap 255).
/// Unknown cells stay unknown through the tools until an output gives them a P (fill_unknown),
/// so that a blur or a product never mixes a guessed value into known ones.
using Layer = Field<double>;

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
inline bool is_unknown(double p) {
  return std::isnan(p);
}

/// The layer as P: unknown cells become `unknown_fitness` (in [0, 1], else Error(kUsage)),
/// then validate_fitness (Error(kInvalidMap) naming `source` and the cell).
FitnessMap fill_unknown(const Layer& layer, double unknown_fitness, std::string_view source);

/// Throws Error(kUsage) naming both sources unless a and b have the same nx, ny, resolution and
/// origin: the tools that combine layers cell by cell refuse to resample silently.
void require_same_grid(const GridGeometry& a, std::string_view a_name, const GridGeometry& b,
                       std::string_view b_name);

}  // namespace ghpf::maptools
