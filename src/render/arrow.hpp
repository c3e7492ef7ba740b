// SPDX-License-Identifier: Apache-2.0
// Anti-aliased arrows: a shaft and a filled triangular head.
#pragma once

#include "canvas.hpp"
#include "ghpf/grid/grid.hpp"
#include "mask.hpp"

namespace ghpf::render::detail {

/// Adds the filled triangle a, b, c (any winding, pixel coordinates) to the mask.
void add_triangle(Mask& mask, Vec2 a, Vec2 b, Vec2 c);

/// A mask holding an arrow from tail to tip whose head is head_length long and as wide as
/// its length; the shaft is shaft_width wide and stops inside the head so the tip stays sharp.
Mask arrow_mask(const Canvas& canvas, Vec2 tail, Vec2 tip, double shaft_width, double head_length);

}  // namespace ghpf::render::detail
