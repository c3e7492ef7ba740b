// SPDX-License-Identifier: Apache-2.0
#include "contour_layer.hpp"

#include <algorithm>
#include <cmath>

#include "mask.hpp"
#include "palette.hpp"

namespace ghpf::render::detail {

namespace {

// Level coordinate f = V * (levels + 1) at a pixel; NaN where the pixel does not take part.
std::vector<float> level_field(const MapSamples& s, int levels) {
  std::vector<float> f(s.v.size(), std::numeric_limits<float>::quiet_NaN());
  // V of eq. (10) lies in [0, 1]; the risk objective's V is metres of risk to the goal, so its
  // levels are spread over [0, max V] instead.
  float top = 1.0f;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (s.admissible[k] >= 0.5f && std::isfinite(s.v[k])) top = std::max(top, s.v[k]);
  }
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (s.admissible[k] >= 0.5f && !std::isnan(s.v[k])) {
      f[k] = s.v[k] / top * static_cast<float>(levels + 1);
    }
  }
  return f;
}

// Derivative of f along one axis at a pixel from its valid neighbours (central if both are).
double derivative(float left, float centre, float right) {
  const bool l = !std::isnan(left);
  const bool r = !std::isnan(right);
  if (l && r) return 0.5 * (static_cast<double>(right) - left);
  if (r) return static_cast<double>(right) - centre;
  if (l) return static_cast<double>(centre) - left;
  return 0.0;
}

}  // namespace

void draw_contours(Canvas& canvas, const MapSamples& s, int levels) {
  if (levels <= 0) return;
  const std::vector<float> f = level_field(s, levels);
  const auto at = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= s.width || y >= s.height) {
      return std::numeric_limits<float>::quiet_NaN();
    }
    return f[s.index(x, y)];
  };
  const double half = 0.5 * kContourWidth;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const float c = at(x, y);
      if (std::isnan(c)) continue;
      const double gx = derivative(at(x - 1, y), c, at(x + 1, y));
      const double gy = derivative(at(x, y - 1), c, at(x, y + 1));
      const double grad = std::hypot(gx, gy);
      // No change across neighbours means no crossing here, even if f sits on a level.
      if (!(grad > 1e-9)) continue;
      const double level =
          std::clamp(std::round(static_cast<double>(c)), 1.0, static_cast<double>(levels));
      const double distance_px = std::abs(c - level) / grad;
      const double cover = band_coverage(distance_px, -half, half);
      if (cover > 0.0) canvas.blend(x, y, kContour, kContourOpacity * static_cast<float>(cover));
    }
  }
}

}  // namespace ghpf::render::detail
