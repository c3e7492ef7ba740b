// SPDX-License-Identifier: Apache-2.0
// A picture of a plan: P as grey shading, V as colour and contours, policy arrows, path, ends.
#pragma once

#include <span>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/render/rgb_image.hpp"

namespace ghpf::render {

struct PictureOptions {
  int max_side_px = 1024;        ///< longest side of the picture; small maps are scaled up to it
  bool potential_colour = true;  ///< tint admissible cells by V
  int contour_count = 16;        ///< iso-V lines; 0 = none
  bool arrows = true;            ///< policy arrows on a regular grid
  int arrow_spacing_px = 28;
};

struct PlanScene {
  const FitnessMap* fitness = nullptr;   ///< required
  const Potential* potential = nullptr;  ///< optional: colour, contours, arrows
  const Field<Vec2>* policy = nullptr;   ///< optional: arrows (u at cell centres, world units)
  /// optional: drift arrows (m/s at cell centres), drawn instead of the policy's, length by speed
  const Field<Vec2>* drift = nullptr;
  std::vector<std::vector<Vec2>> paths;  ///< world metres; the first is drawn most prominently
  std::vector<Vec2> starts;              ///< world metres
  std::vector<Vec2> goals;               ///< world metres
};

/// Renders the scene north-up (row 0 of the image is the north edge).
RgbImage draw_plan(const PlanScene& scene, const PictureOptions& options = {});

}  // namespace ghpf::render
