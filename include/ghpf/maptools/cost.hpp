// SPDX-License-Identifier: Apache-2.0
// Occupancy and cost grids to P, in nav2's conventions (docs/maptools.md has the tables).
#pragma once

#include <cstdint>

#include "ghpf/grid/grid.hpp"
#include "ghpf/maptools/layer.hpp"

namespace ghpf::maptools {

/// nav_msgs/OccupancyGrid values: 0..100 -> P = 1 - occ/100 (free 1, occupied 0), -1 -> unknown.
/// Any other value is Error(kInvalidMap) naming the cell.
Layer occupancy_to_layer(const Field<std::int8_t>& occupancy);

/// The same for occupancy values held as doubles (an occupancy .npy): integers -1..100 only.
Layer occupancy_values_to_layer(const Field<double>& occupancy);

/// nav2_costmap_2d costs (0..255, integers, e.g. a saved costmap image or .npy):
///   0 FREE_SPACE .. 252: P = 1 - cost/253 (graded: 252 -> 1/253, still admissible);
///   253 INSCRIBED_INFLATED_OBSTACLE and 254 LETHAL_OBSTACLE: P = 0 (the robot's footprint
///   would touch an obstacle: the forbidden set of eq. 1);
///   255 NO_INFORMATION: unknown.
/// Any other value is Error(kInvalidMap) naming the cell.
Layer costmap_to_layer(const Field<double>& cost);

}  // namespace ghpf::maptools
