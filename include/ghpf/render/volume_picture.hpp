// SPDX-License-Identifier: Apache-2.0
// A picture of a plan in a volume: slices through the path and a projection, as one image.
#pragma once

#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "ghpf/render/rgb_image.hpp"

namespace ghpf::render {

struct VolumeScene {
  const FitnessVolume* fitness = nullptr;      ///< required
  const VolumePotential* potential = nullptr;  ///< optional: colour and contours in the slices
  std::vector<std::vector<Vec3>> paths;        ///< world metres; the first drawn most prominently
  std::vector<Vec3> starts;                    ///< world metres
  Vec3 goal{};
};

/// Four panels in a 2 x 2 grid, each drawn by draw_plan: top left the horizontal (x-y) slice
/// through the first path's middle point (the first start, or the goal, without one), top right the
/// projection along z (P the smallest over each column: any wall in it shows), bottom left the x-z
/// slice and bottom right the y-z slice through the same point. Every panel shows the whole path
/// projected onto its plane, the start and the goal; the slices show P and V in that plane.
/// `options.max_side_px` is the longest side of one panel; arrows are not drawn.
RgbImage draw_volume_plan(const VolumeScene& scene, const PictureOptions& options = {});

}  // namespace ghpf::render
