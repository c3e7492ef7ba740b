// SPDX-License-Identifier: Apache-2.0
// Paths and start/goal markers, drawn over everything else.
#pragma once

#include <span>
#include <vector>

#include "canvas.hpp"
#include "ghpf/grid/grid.hpp"
#include "picture_frame.hpp"

namespace ghpf::render::detail {

/// Draws every path (world metres) as an outlined thick line: the first one widest, in red,
/// and on top; the rest thinner in distinct colours. Line width follows the picture size.
void draw_paths(Canvas& canvas, const PictureFrame& frame,
                std::span<const std::vector<Vec2>> paths);

/// Draws goals (magenta disc inside a magenta ring) and then starts (green discs), each with a
/// dark outline, so a start stays visible even where it coincides with a goal.
void draw_markers(Canvas& canvas, const PictureFrame& frame, std::span<const Vec2> starts,
                  std::span<const Vec2> goals);

}  // namespace ghpf::render::detail
