// SPDX-License-Identifier: Apache-2.0
// Where the map lies in the picture: size, scale and the exact world <-> pixel mapping.
#pragma once

#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::render::detail {

/// One contribution to a pixel's footprint along one axis: cell index and overlap length.
struct Overlap {
  int cell = 0;
  double weight = 0.0;
};

/// The picture's frame. Pixel coordinates are continuous, x to the right and y DOWN, pixel
/// (x, y) spanning [x, x+1) x [y, y+1); the map's north edge is y = 0.
class PictureFrame {
 public:
  /// Scales the longest side of the map to max_side_px (up or down), keeping cells square.
  PictureFrame(const GridGeometry& geometry, int max_side_px);

  int width() const { return width_; }
  int height() const { return height_; }
  double scale() const { return scale_; }  ///< pixels per cell side
  const GridGeometry& geometry() const { return geometry_; }
  bool upsampled() const { return scale_ >= 1.0; }

  /// World metres to pixel coordinates: px = gx * scale, py = (ny - gy) * scale.
  Vec2 world_to_pixel(Vec2 world) const;
  /// Continuous grid coordinates (cell units, y north) to pixel coordinates.
  Vec2 grid_to_pixel(Vec2 grid) const;
  /// Pixel coordinates to continuous grid coordinates.
  Vec2 pixel_to_grid(Vec2 pixel) const;

  /// Cells under each pixel column / row with their overlap (in cells). When the map is scaled
  /// up this is the one cell under the pixel centre (nearest neighbour: crisp squares); when it
  /// is scaled down it is every cell the pixel covers, for an area average.
  const std::vector<Overlap>& column(int x) const { return columns_[static_cast<std::size_t>(x)]; }
  const std::vector<Overlap>& row(int y) const { return rows_[static_cast<std::size_t>(y)]; }

 private:
  GridGeometry geometry_;
  double scale_ = 1.0;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::vector<Overlap>> columns_;
  std::vector<std::vector<Overlap>> rows_;
};

}  // namespace ghpf::render::detail
