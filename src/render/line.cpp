// SPDX-License-Identifier: Apache-2.0
#include "line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ghpf::render::detail {

namespace {

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Distance from p to the segment a-b (a point when a == b).
double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

}  // namespace

void add_segment(Mask& mask, Vec2 a, Vec2 b, double width) {
  if (!finite(a) || !finite(b) || !(width > 0.0)) return;
  const double half = 0.5 * width;
  const auto [x_lo, x_hi] = mask.columns(std::min(a.x, b.x) - half, std::max(a.x, b.x) + half);
  const auto [y_lo, y_hi] = mask.rows(std::min(a.y, b.y) - half, std::max(a.y, b.y) + half);
  for (int y = y_lo; y < y_hi; ++y) {
    for (int x = x_lo; x < x_hi; ++x) {
      const double d = segment_distance({x + 0.5, y + 0.5}, a, b);
      const double c = band_coverage(d, -half, half);
      if (c > 0.0) mask.add(x, y, static_cast<float>(c));
    }
  }
}

Mask polyline_mask(const Canvas& canvas, std::span<const Vec2> points, double width) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec2 lo{kInf, kInf};
  Vec2 hi{-kInf, -kInf};
  for (const Vec2& p : points) {
    if (!finite(p)) continue;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double reach = 0.5 * width + 1.0;
  Mask mask(canvas, {lo.x - reach, lo.y - reach}, {hi.x + reach, hi.y + reach});
  if (mask.empty()) return mask;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!finite(points[k])) continue;
    const bool has_next = k + 1 < points.size() && finite(points[k + 1]);
    const bool has_prev = k > 0 && finite(points[k - 1]);
    if (has_next) {
      add_segment(mask, points[k], points[k + 1], width);
    } else if (!has_prev) {
      add_segment(mask, points[k], points[k], width);  // a lone point: draw a dot
    }
  }
  return mask;
}

}  // namespace ghpf::render::detail
