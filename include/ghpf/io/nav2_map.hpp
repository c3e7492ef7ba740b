// SPDX-License-Identifier: Apache-2.0
// nav2 map_server maps (YAML + PGM/PNG) with nav2's own semantics (map_io.cpp).
#pragma once

#include <cstdint>
#include <filesystem>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

enum class Nav2Mode { kTrinary, kScale, kRaw };

/// The YAML file's content. `image` is resolved relative to the YAML file.
struct Nav2MapInfo {
  std::filesystem::path image;
  double resolution = 0.0;
  Vec2 origin{};     ///< pose of the lower-left pixel's corner, metres
  double yaw = 0.0;  ///< read and kept; ghpf grids are axis-aligned (yaw is reported, not used)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  Nav2Mode mode = Nav2Mode::kTrinary;
};

/// Parses and checks the YAML (Error kFormat naming the file and key for missing or bad keys).
Nav2MapInfo read_nav2_yaml(const std::filesystem::path& yaml);

/// nav_msgs/OccupancyGrid data: 0..100, -1 unknown; row 0 the SOUTH edge (ROS order).
Field<std::int8_t> load_nav2_occupancy(const Nav2MapInfo& info);

/// Occupancy to fitness: free 0 -> 1, occupied 100 -> 0, graded P = 1 - occ/100 (scale/raw),
/// unknown -1 -> unknown_fitness.
FitnessMap occupancy_to_fitness(const Field<std::int8_t>& occupancy, double unknown_fitness);

}  // namespace ghpf::io
