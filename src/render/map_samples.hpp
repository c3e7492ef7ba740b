// SPDX-License-Identifier: Apache-2.0
// The map and potential resampled to picture pixels: the data the shading and contour layers
// draw from, computed once.
#pragma once

#include <cstddef>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/potential.hpp"
#include "picture_frame.hpp"

namespace ghpf::render::detail {

struct MapSamples {
  int width = 0;
  int height = 0;
  std::vector<float> p;           ///< mean P under the pixel, [0, 1]
  std::vector<float> admissible;  ///< fraction of the pixel over admissible cells, [0, 1]
  std::vector<float> v;           ///< V over the admissible part; NaN where there is none

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
};

/// Samples P (nearest cell when scaled up, area mean when scaled down) and, with a potential,
/// V: bilinear between admissible cell centres when scaled up (smooth colour and contours
/// over crisp cells), the area mean over admissible cells when scaled down. Inadmissible cells
/// never contribute to V: their stored V = 1 is a placeholder, not a value of the field.
MapSamples sample_map(const PictureFrame& frame, const FitnessMap& fitness,
                      const Potential* potential);

}  // namespace ghpf::render::detail
