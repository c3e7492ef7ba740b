// SPDX-License-Identifier: Apache-2.0
#include "overlay_layer.hpp"

#include <algorithm>

#include "disc.hpp"
#include "line.hpp"
#include "palette.hpp"

namespace ghpf::render::detail {

namespace {

constexpr double kOutlineWidth = 1.2;  // pixels on each side of a path or marker

// Width of the main path: readable on a 256 px thumbnail and not a smear on a large poster.
double main_width(const Canvas& canvas) {
  return std::clamp(std::max(canvas.width(), canvas.height()) / 220.0, 2.5, 8.0);
}

void draw_path(Canvas& canvas, const PictureFrame& frame, const std::vector<Vec2>& world,
               double width, Rgb colour) {
  std::vector<Vec2> px;
  px.reserve(world.size());
  for (const Vec2& p : world) px.push_back(frame.world_to_pixel(p));
  paint(canvas, polyline_mask(canvas, px, width + 2.0 * kOutlineWidth), kOutline, 0.85f);
  paint(canvas, polyline_mask(canvas, px, width), colour);
}

}  // namespace

void draw_paths(Canvas& canvas, const PictureFrame& frame,
                std::span<const std::vector<Vec2>> paths) {
  const double width = main_width(canvas);
  // Back to front, so the first path ends up on top.
  for (std::size_t k = paths.size(); k-- > 1;) {
    draw_path(canvas, frame, paths[k], 0.65 * width, kOtherPaths[(k - 1) % kOtherPaths.size()]);
  }
  if (!paths.empty()) draw_path(canvas, frame, paths.front(), width, kMainPath);
}

void draw_markers(Canvas& canvas, const PictureFrame& frame, std::span<const Vec2> starts,
                  std::span<const Vec2> goals) {
  const double r = std::max(4.0, 1.6 * main_width(canvas) + 1.0);
  // The goal is a bullseye a little larger than the start disc, so both read when adjacent.
  const double rg = 1.25 * r;
  for (const Vec2& g : goals) {
    const Vec2 c = frame.world_to_pixel(g);
    paint(canvas, disc_mask(canvas, c, rg + kOutlineWidth), kOutline, 0.85f);
    paint(canvas, ring_mask(canvas, c, 0.68 * rg, rg), kGoal);
    paint(canvas, ring_mask(canvas, c, 0.42 * rg, 0.68 * rg), kGoalGap);
    paint(canvas, disc_mask(canvas, c, 0.42 * rg), kGoal);
  }
  for (const Vec2& s : starts) {
    const Vec2 c = frame.world_to_pixel(s);
    paint(canvas, disc_mask(canvas, c, r + kOutlineWidth), kOutline, 0.85f);
    paint(canvas, disc_mask(canvas, c, r), kStart);
  }
}

}  // namespace ghpf::render::detail
