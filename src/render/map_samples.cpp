// SPDX-License-Identifier: Apache-2.0
#include "map_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ghpf::render::detail {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

double fitness_value(double p) {
  return std::isfinite(p) ? std::clamp(p, 0.0, 1.0) : 0.0;
}

bool has_value(const Potential& potential, int i, int j) {
  return is_admissible(potential.state(i, j)) && std::isfinite(potential.v(i, j));
}

// V at continuous grid point g, bilinear between the four nearest cell centres, renormalised
// over the admissible ones so that walls do not drag the field towards their placeholder.
float bilinear_v(const Potential& potential, Vec2 g) {
  const int nx = potential.v.nx();
  const int ny = potential.v.ny();
  const double sx = g.x - 0.5;
  const double sy = g.y - 0.5;
  const int i0 = static_cast<int>(std::floor(sx));
  const int j0 = static_cast<int>(std::floor(sy));
  const double tx = sx - i0;
  const double ty = sy - j0;
  double sum = 0.0;
  double weight = 0.0;
  for (int dj = 0; dj < 2; ++dj) {
    for (int di = 0; di < 2; ++di) {
      const int i = std::clamp(i0 + di, 0, nx - 1);
      const int j = std::clamp(j0 + dj, 0, ny - 1);
      if (!has_value(potential, i, j)) continue;
      const double w = (di ? tx : 1.0 - tx) * (dj ? ty : 1.0 - ty);
      sum += w * potential.v(i, j);
      weight += w;
    }
  }
  return weight > 0.0 ? static_cast<float>(std::clamp(sum / weight, 0.0, 1.0)) : kNaN;
}

}  // namespace

MapSamples sample_map(const PictureFrame& frame, const FitnessMap& fitness,
                      const Potential* potential) {
  MapSamples s;
  s.width = frame.width();
  s.height = frame.height();
  const std::size_t n = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
  s.p.assign(n, 0.0f);
  s.admissible.assign(n, 0.0f);
  s.v.assign(n, kNaN);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      double sum_w = 0.0;
      double sum_p = 0.0;
      double sum_a = 0.0;
      double sum_v = 0.0;
      for (const Overlap& r : frame.row(y)) {
        for (const Overlap& c : frame.column(x)) {
          const double w = r.weight * c.weight;
          sum_w += w;
          sum_p += w * fitness_value(fitness(c.cell, r.cell));
          if (potential != nullptr && has_value(*potential, c.cell, r.cell)) {
            sum_a += w;
            sum_v += w * potential->v(c.cell, r.cell);
          }
        }
      }
      const std::size_t k = s.index(x, y);
      s.p[k] = static_cast<float>(sum_p / sum_w);
      s.admissible[k] = static_cast<float>(sum_a / sum_w);
      if (sum_a <= 0.0) continue;
      s.v[k] = frame.upsampled() ? bilinear_v(*potential, frame.pixel_to_grid({x + 0.5, y + 0.5}))
                                 : static_cast<float>(std::clamp(sum_v / sum_a, 0.0, 1.0));
    }
  }
  return s;
}

}  // namespace ghpf::render::detail
