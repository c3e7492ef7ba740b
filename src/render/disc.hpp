// SPDX-License-Identifier: Apache-2.0
// Anti-aliased discs and rings, for start and goal markers.
#pragma once

#include "canvas.hpp"
#include "ghpf/grid/grid.hpp"
#include "mask.hpp"

namespace ghpf::render::detail {

/// A mask holding the disc of the given radius (pixels) around centre (pixel coordinates).
Mask disc_mask(const Canvas& canvas, Vec2 centre, double radius);

/// A mask holding the annulus inner <= r <= outer around centre.
Mask ring_mask(const Canvas& canvas, Vec2 centre, double inner, double outer);

}  // namespace ghpf::render::detail
