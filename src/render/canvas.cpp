// SPDX-License-Identifier: Apache-2.0
#include "canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ghpf::render::detail {

Canvas::Canvas(int width, int height)
    : width_(width),
      height_(height),
      rgb_(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f) {}

Rgb Canvas::get(int x, int y) const {
  const std::size_t k = offset(x, y);
  return {rgb_[k], rgb_[k + 1], rgb_[k + 2]};
}

void Canvas::set(int x, int y, Rgb c) {
  if (!contains(x, y)) return;
  const std::size_t k = offset(x, y);
  rgb_[k] = c.r;
  rgb_[k + 1] = c.g;
  rgb_[k + 2] = c.b;
}

void Canvas::blend(int x, int y, Rgb c, float alpha) {
  if (!contains(x, y) || !(alpha > 0.0f)) return;
  set(x, y, lerp(get(x, y), c, std::min(alpha, 1.0f)));
}

RgbImage Canvas::to_image() const {
  RgbImage image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(rgb_.size());
  std::transform(rgb_.begin(), rgb_.end(), image.rgb.begin(), [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  });
  return image;
}

}  // namespace ghpf::render::detail
