// SPDX-License-Identifier: Apache-2.0
#include "arrow_layer.hpp"

#include <algorithm>
#include <cmath>

#include "arrow.hpp"
#include "palette.hpp"

namespace ghpf::render::detail {

namespace {

bool arrow_allowed(const FitnessMap& fitness, const Potential* potential, int i, int j) {
  if (potential != nullptr) return is_admissible(potential->state(i, j));
  return fitness(i, j) > 0.0;
}

// Per pixel, how much of it arrows may cover: its admissible fraction with a potential, and
// whether it shows any P > 0 without one.
std::vector<float> arrow_ground(const MapSamples& samples, bool has_potential) {
  if (has_potential) return samples.admissible;
  std::vector<float> ground(samples.p.size());
  for (std::size_t k = 0; k < ground.size(); ++k) ground[k] = samples.p[k] > 0.0f ? 1.0f : 0.0f;
  return ground;
}

}  // namespace

void draw_arrows(Canvas& canvas, const PictureFrame& frame, const FitnessMap& fitness,
                 const Potential* potential, const MapSamples& samples, const Field<Vec2>& policy,
                 int spacing_px, bool scale_by_magnitude) {
  const std::vector<float> ground = arrow_ground(samples, potential != nullptr);
  const int stride = std::max(1, static_cast<int>(std::ceil(spacing_px / frame.scale() - 1e-9)));
  const double full_length = 0.62 * spacing_px;
  const double shaft = std::clamp(0.05 * spacing_px, 1.0, 2.5);
  const GridGeometry& g = frame.geometry();
  // Where V is flat (regions reached only through the start or the goal, whose exact V is
  // constant) u is rounding noise of the solve; an arrow there would show a direction that is
  // not there. V carries ~1e-10 relative error, so |u| below 1e-8 of its largest value is noise.
  double largest = 0.0;
  for (const Vec2 v : policy.values()) {
    if (std::isfinite(norm(v))) largest = std::max(largest, norm(v));
  }
  const double noise = 1e-8 * largest;
  // Rows counted from the north edge so the top-left arrow sits half a stride from the corner,
  // as the eye reads the picture.
  for (int row = stride / 2; row < g.ny; row += stride) {
    const int j = g.ny - 1 - row;
    for (int i = stride / 2; i < g.nx; i += stride) {
      if (!arrow_allowed(fitness, potential, i, j)) continue;
      const Vec2 u = policy(i, j);
      const double n = norm(u);
      if (!std::isfinite(n) || n == 0.0 || n < noise) continue;
      // Drift arrows show speed by length (down to a visible stub); policy arrows direction only.
      const double length =
          scale_by_magnitude ? std::max(0.25, n / largest) * full_length : full_length;
      const double head = std::max(3.0, 0.38 * length);
      // World y is north, picture y is down: flip the y component.
      const Vec2 dir{u.x / n, -u.y / n};
      const Vec2 centre = frame.grid_to_pixel({i + 0.5, j + 0.5});
      const Vec2 tail = centre - (0.5 * length) * dir;
      const Vec2 tip = centre + (0.5 * length) * dir;
      // The halo is the same arrow grown by about a pixel all round.
      paint_clipped(canvas,
                    arrow_mask(canvas, tail - dir, tip + 1.5 * dir, shaft + 2.0, head + 3.0),
                    kArrowHalo, kArrowHaloOpacity, ground);
      paint_clipped(canvas, arrow_mask(canvas, tail, tip, shaft, head),
                    scale_by_magnitude ? kDriftArrow : kArrow, kArrowOpacity, ground);
    }
  }
}

}  // namespace ghpf::render::detail
