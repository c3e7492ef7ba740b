// SPDX-License-Identifier: Apache-2.0
#include "mask.hpp"

#include <algorithm>
#include <cmath>

namespace ghpf::render::detail {

namespace {

int clamp_floor(double v, int lo, int hi) {
  if (!(v > lo)) return lo;  // also NaN
  if (v >= hi) return hi;
  return static_cast<int>(std::floor(v));
}

}  // namespace

Mask::Mask(const Canvas& canvas, Vec2 lo, Vec2 hi) {
  x0_ = clamp_floor(lo.x, 0, canvas.width());
  y0_ = clamp_floor(lo.y, 0, canvas.height());
  const int x_end = clamp_floor(hi.x + 1.0, 0, canvas.width());
  const int y_end = clamp_floor(hi.y + 1.0, 0, canvas.height());
  width_ = std::max(0, x_end - x0_);
  height_ = std::max(0, y_end - y0_);
  cov_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0f);
}

std::pair<int, int> Mask::span(double lo, double hi, int first, int last) {
  if (!(lo <= hi)) return {first, first};  // also NaN
  const int a = clamp_floor(lo - 1.0, first, last);
  const int b = clamp_floor(hi + 2.0, first, last);
  return {a, std::max(a, b)};
}

double band_coverage(double d, double lo, double hi) {
  return std::clamp(std::min(d + 0.5, hi) - std::max(d - 0.5, lo), 0.0, 1.0);
}

void paint(Canvas& canvas, const Mask& mask, Rgb c, float alpha) {
  for (int y = mask.y0(); y < mask.y1(); ++y) {
    for (int x = mask.x0(); x < mask.x1(); ++x) {
      const float a = mask.at(x, y);
      if (a > 0.0f) canvas.blend(x, y, c, alpha * a);
    }
  }
}

void paint_clipped(Canvas& canvas, const Mask& mask, Rgb c, float alpha,
                   const std::vector<float>& clip) {
  for (int y = mask.y0(); y < mask.y1(); ++y) {
    for (int x = mask.x0(); x < mask.x1(); ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * static_cast<std::size_t>(canvas.width()) +
                            static_cast<std::size_t>(x);
      const float a = mask.at(x, y) * clip[k];
      if (a > 0.0f) canvas.blend(x, y, c, alpha * a);
    }
  }
}

}  // namespace ghpf::render::detail
