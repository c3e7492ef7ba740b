// SPDX-License-Identifier: Apache-2.0
// Anti-aliased thick lines (capsules: round caps and round joins).
#pragma once

#include <span>

#include "canvas.hpp"
#include "ghpf/grid/grid.hpp"
#include "mask.hpp"

namespace ghpf::render::detail {

/// Adds the segment a-b of the given width (pixels) to the mask.
void add_segment(Mask& mask, Vec2 a, Vec2 b, double width);

/// A mask holding the polyline through `points` (pixel coordinates). Non-finite points break
/// the line; an isolated point becomes a dot of the line's width.
Mask polyline_mask(const Canvas& canvas, std::span<const Vec2> points, double width);

}  // namespace ghpf::render::detail
