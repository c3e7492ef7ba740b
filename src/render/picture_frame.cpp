// SPDX-License-Identifier: Apache-2.0
#include "picture_frame.hpp"

#include <algorithm>
#include <cmath>

namespace ghpf::render::detail {

namespace {

// Cells of [0, n) overlapped by the interval [lo, hi) of grid coordinates.
std::vector<Overlap> overlaps(double lo, double hi, int n) {
  std::vector<Overlap> out;
  lo = std::max(lo, 0.0);
  hi = std::min(hi, static_cast<double>(n));
  for (int c = static_cast<int>(std::floor(lo)); c < n && c < hi; ++c) {
    const double w = std::min(hi, c + 1.0) - std::max(lo, static_cast<double>(c));
    if (w > 0.0) out.push_back({c, w});
  }
  return out;
}

// The cell under coordinate g, clamped to the grid (a pixel centre may sit a hair outside the
// map when the picture side was rounded up).
std::vector<Overlap> nearest(double g, int n) {
  return {{std::clamp(static_cast<int>(std::floor(g)), 0, n - 1), 1.0}};
}

}  // namespace

PictureFrame::PictureFrame(const GridGeometry& geometry, int max_side_px) : geometry_(geometry) {
  // The longest side gets exactly max_side_px; the other side is rounded, so the mapping stays
  // one exact scale on both axes and a world point lands where the formula says.
  const int longest = std::max(geometry.nx, geometry.ny);
  scale_ = static_cast<double>(max_side_px) / static_cast<double>(longest);
  width_ = std::max(1, static_cast<int>(std::lround(geometry.nx * scale_)));
  height_ = std::max(1, static_cast<int>(std::lround(geometry.ny * scale_)));

  columns_.resize(static_cast<std::size_t>(width_));
  for (int x = 0; x < width_; ++x) {
    columns_[static_cast<std::size_t>(x)] =
        upsampled() ? nearest((x + 0.5) / scale_, geometry.nx)
                    : overlaps(x / scale_, (x + 1) / scale_, geometry.nx);
  }
  rows_.resize(static_cast<std::size_t>(height_));
  const double ny = geometry.ny;
  for (int y = 0; y < height_; ++y) {
    rows_[static_cast<std::size_t>(y)] =
        upsampled() ? nearest(ny - (y + 0.5) / scale_, geometry.ny)
                    : overlaps(ny - (y + 1) / scale_, ny - y / scale_, geometry.ny);
  }
  // Rounding can leave a last pixel just past the map with nothing under it; give it the edge
  // cell rather than a hole.
  for (auto& c : columns_) {
    if (c.empty()) c = nearest(geometry.nx - 0.5, geometry.nx);
  }
  for (auto& r : rows_) {
    if (r.empty()) r = nearest(0.5, geometry.ny);
  }
}

Vec2 PictureFrame::world_to_pixel(Vec2 world) const {
  return grid_to_pixel(geometry_.world_to_grid(world));
}

Vec2 PictureFrame::grid_to_pixel(Vec2 grid) const {
  return {grid.x * scale_, (geometry_.ny - grid.y) * scale_};
}

Vec2 PictureFrame::pixel_to_grid(Vec2 pixel) const {
  return {pixel.x / scale_, geometry_.ny - pixel.y / scale_};
}

}  // namespace ghpf::render::detail
