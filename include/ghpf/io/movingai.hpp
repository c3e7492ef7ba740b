// SPDX-License-Identifier: Apache-2.0
// MovingAI grid benchmark maps (.map) and scenarios (.scen) (Sturtevant 2012).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

/// Reads a `.map` (type octile): passable '.', 'G', 'S' -> P = 1; '@', 'O', 'T', 'W' -> 0.
/// Row 0 of the file is the top; the field's row 0 is the south edge. Resolution 1 m, origin 0.
FitnessMap read_movingai_map(const std::filesystem::path& path);

/// One problem of a `.scen` file, with x = column and y = row counted from the TOP, as printed.
struct ScenarioEntry {
  int bucket = 0;
  std::string map;
  int width = 0;
  int height = 0;
  int start_x = 0, start_y = 0;
  int goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;
};

/// Reads `version 1` (tabs) and `version 1.0` (spaces) files.
std::vector<ScenarioEntry> read_movingai_scen(const std::filesystem::path& path);

/// The scenario's start/goal as ghpf cells (row counted from the south) for a map of `height`.
CellIndex scenario_start_cell(const ScenarioEntry& e);
CellIndex scenario_goal_cell(const ScenarioEntry& e);

}  // namespace ghpf::io
