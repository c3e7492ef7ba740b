// SPDX-License-Identifier: Apache-2.0
#include "arrow.hpp"

#include <algorithm>
#include <cmath>

#include "line.hpp"

namespace ghpf::render::detail {

namespace {

double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

// Signed distance of p from the line through a-b, positive on the side of `inside`.
double edge_distance(Vec2 p, Vec2 a, Vec2 b, double orientation) {
  const Vec2 ab = b - a;
  const double len = norm(ab);
  if (len == 0.0) return -1.0;
  return orientation * cross(ab, p - a) / len;
}

}  // namespace

void add_triangle(Mask& mask, Vec2 a, Vec2 b, Vec2 c) {
  const double area2 = cross(b - a, c - a);
  if (!std::isfinite(area2) || area2 == 0.0) return;
  const double orientation = area2 > 0.0 ? 1.0 : -1.0;
  const auto [x_lo, x_hi] = mask.columns(std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}));
  const auto [y_lo, y_hi] = mask.rows(std::min({a.y, b.y, c.y}), std::max({a.y, b.y, c.y}));
  for (int y = y_lo; y < y_hi; ++y) {
    for (int x = x_lo; x < x_hi; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      // The nearest edge decides: for a convex shape this is the distance to the boundary
      // inside, and a lower bound of it outside, which is what a one-pixel ramp needs.
      const double d =
          std::min({edge_distance(p, a, b, orientation), edge_distance(p, b, c, orientation),
                    edge_distance(p, c, a, orientation)});
      const double cov = std::clamp(d + 0.5, 0.0, 1.0);
      if (cov > 0.0) mask.add(x, y, static_cast<float>(cov));
    }
  }
}

Mask arrow_mask(const Canvas& canvas, Vec2 tail, Vec2 tip, double shaft_width, double head_length) {
  const double reach = std::max(shaft_width, head_length) + 1.0;
  Mask mask(canvas, {std::min(tail.x, tip.x) - reach, std::min(tail.y, tip.y) - reach},
            {std::max(tail.x, tip.x) + reach, std::max(tail.y, tip.y) + reach});
  const Vec2 along = tip - tail;
  const double length = norm(along);
  if (mask.empty() || !(length > 0.0) || !std::isfinite(length)) return mask;
  const Vec2 dir = (1.0 / length) * along;
  const Vec2 normal{-dir.y, dir.x};
  const double head = std::min(head_length, length);
  const Vec2 base = tip - head * dir;
  add_segment(mask, tail, tip - 0.5 * head * dir, shaft_width);
  add_triangle(mask, tip, base + (0.5 * head) * normal, base - (0.5 * head) * normal);
  return mask;
}

}  // namespace ghpf::render::detail
