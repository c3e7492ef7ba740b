// SPDX-License-Identifier: Apache-2.0
// Iso-V lines.
#pragma once

#include "canvas.hpp"
#include "map_samples.hpp"

namespace ghpf::render::detail {

/// Draws `levels` iso-lines V = k / (levels + 1), k = 1..levels, where V crosses a level
/// between neighbouring pixels, anti-aliased by the distance to the crossing estimated from
/// the local gradient. Only pixels mostly over admissible cells take part.
void draw_contours(Canvas& canvas, const MapSamples& samples, int levels);

}  // namespace ghpf::render::detail
