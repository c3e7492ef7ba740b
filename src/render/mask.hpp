// SPDX-License-Identifier: Apache-2.0
// Coverage masks: shapes are rasterised into a mask (union by max) and the mask is blended
// once, so the joints of a translucent polyline or the head and shaft of an arrow are not
// painted twice and do not show darker seams.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "canvas.hpp"
#include "colour.hpp"
#include "ghpf/grid/grid.hpp"

namespace ghpf::render::detail {

/// Coverage in [0, 1] over a rectangle of canvas pixels. Pixel (x, y) spans [x, x+1) x [y, y+1)
/// in continuous pixel coordinates, so its centre is (x + 0.5, y + 0.5).
class Mask {
 public:
  /// The pixels touched by the box [lo, hi] (pixel coordinates), clipped to the canvas.
  Mask(const Canvas& canvas, Vec2 lo, Vec2 hi);

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int x1() const { return x0_ + width_; }  ///< one past the last column
  int y1() const { return y0_ + height_; }
  bool empty() const { return width_ <= 0 || height_ <= 0; }

  float at(int x, int y) const { return cov_[offset(x, y)]; }

  /// Columns [first, last) of the mask that the pixel-coordinate range [lo, hi] touches, with a
  /// pixel of margin. Clamped before converting, so far-off shapes cannot overflow an int.
  std::pair<int, int> columns(double lo, double hi) const { return span(lo, hi, x0_, x1()); }
  std::pair<int, int> rows(double lo, double hi) const { return span(lo, hi, y0_, y1()); }
  /// Union with another shape's coverage at (x, y), which must lie inside the mask.
  void add(int x, int y, float coverage) {
    float& c = cov_[offset(x, y)];
    if (coverage > c) c = coverage;
  }

 private:
  static std::pair<int, int> span(double lo, double hi, int first, int last);
  std::size_t offset(int x, int y) const {
    return static_cast<std::size_t>(y - y0_) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x - x0_);
  }

  int x0_ = 0;
  int y0_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::vector<float> cov_;
};

/// Covered fraction of a unit pixel whose centre lies at signed distance d across a band
/// [lo, hi]: the 1D box overlap, exact for axis-aligned edges and close enough otherwise.
double band_coverage(double d, double lo, double hi);

/// Blends colour c into the canvas with opacity alpha * coverage.
void paint(Canvas& canvas, const Mask& mask, Rgb c, float alpha = 1.0f);

/// As paint, with the coverage further scaled by clip[y * width + x] in [0, 1] (one value per
/// canvas pixel): keeps a layer off part of the picture.
void paint_clipped(Canvas& canvas, const Mask& mask, Rgb c, float alpha,
                   const std::vector<float>& clip);

}  // namespace ghpf::render::detail
