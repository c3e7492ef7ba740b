// SPDX-License-Identifier: Apache-2.0
// A float RGB working surface: layers blend into it and it is quantised to 8 bits once, so
// stacked translucent layers do not accumulate rounding error.
#pragma once

#include <cstddef>
#include <vector>

#include "colour.hpp"
#include "ghpf/render/rgb_image.hpp"

namespace ghpf::render::detail {

class Canvas {
 public:
  Canvas(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  Rgb get(int x, int y) const;
  void set(int x, int y, Rgb c);
  /// Source-over blend of c with opacity alpha in [0, 1]; pixels outside are ignored.
  void blend(int x, int y, Rgb c, float alpha);

  /// Row 0 of the canvas becomes row 0 (the top) of the image.
  RgbImage to_image() const;

 private:
  std::size_t offset(int x, int y) const {
    return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                static_cast<std::size_t>(x));
  }

  int width_;
  int height_;
  std::vector<float> rgb_;
};

}  // namespace ghpf::render::detail
