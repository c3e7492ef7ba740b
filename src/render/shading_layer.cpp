// SPDX-License-Identifier: Apache-2.0
#include "shading_layer.hpp"

#include <cmath>

#include "colormap.hpp"
#include "palette.hpp"

namespace ghpf::render::detail {

void draw_shading(Canvas& canvas, const MapSamples& samples, bool tint) {
  for (int y = 0; y < samples.height; ++y) {
    for (int x = 0; x < samples.width; ++x) {
      const std::size_t k = samples.index(x, y);
      const float p = samples.p[k];
      const Rgb grey{p, p, p};
      const float v = samples.v[k];
      if (!tint || std::isnan(v) || samples.admissible[k] <= 0.0f) {
        canvas.set(x, y, grey);
        continue;
      }
      // The tint is darkened with P so that the map stays readable through the colour.
      const Rgb colour = scaled(viridis(v), kTintFloor + (1.0f - kTintFloor) * p);
      canvas.set(x, y, lerp(grey, colour, kTintOpacity * samples.admissible[k]));
    }
  }
}

}  // namespace ghpf::render::detail
