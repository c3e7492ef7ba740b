// SPDX-License-Identifier: Apache-2.0
#include "disc.hpp"

#include <cmath>

namespace ghpf::render::detail {

Mask ring_mask(const Canvas& canvas, Vec2 centre, double inner, double outer) {
  const double reach = outer + 1.0;
  Mask mask(canvas, {centre.x - reach, centre.y - reach}, {centre.x + reach, centre.y + reach});
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !(outer > inner)) return mask;
  for (int y = mask.y0(); y < mask.y1(); ++y) {
    for (int x = mask.x0(); x < mask.x1(); ++x) {
      const double d = norm(Vec2{x + 0.5, y + 0.5} - centre);
      const double c = band_coverage(d, inner, outer);
      if (c > 0.0) mask.add(x, y, static_cast<float>(c));
    }
  }
  return mask;
}

Mask disc_mask(const Canvas& canvas, Vec2 centre, double radius) {
  // A disc is the ring from -radius: the band then covers the centre pixel symmetrically.
  return ring_mask(canvas, centre, -radius, radius);
}

}  // namespace ghpf::render::detail
