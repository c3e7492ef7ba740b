// SPDX-License-Identifier: Apache-2.0
// Hand-built maps and potentials for the renderer's tests: the renderer must not depend on the
// solver being right (or written) to be tested.
#pragma once

#include <cstdint>
#include <functional>

#include "ghpf/grid/grid.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::render::test {

inline GridGeometry geometry(int nx, int ny, double resolution = 1.0, Vec2 origin = {}) {
  GridGeometry g;
  g.nx = nx;
  g.ny = ny;
  g.resolution = resolution;
  g.origin = origin;
  return g;
}

/// A map with P(i, j) = f(i, j).
inline FitnessMap make_map(const GridGeometry& g, const std::function<double(int, int)>& f) {
  FitnessMap p(g, 0.0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) p(i, j) = f(i, j);
  }
  return p;
}

/// A potential over `map` with V(i, j) = v(i, j) in admissible cells; P = 0 cells are
/// forbidden and hold the placeholder V = 1 the solver writes there.
inline Potential make_potential(const FitnessMap& map, const std::function<double(int, int)>& v) {
  Potential pot;
  pot.v = Field<double>(map.geometry(), 1.0);
  pot.state = Field<CellState>(map.geometry(), CellState::kActive);
  for (int j = 0; j < map.ny(); ++j) {
    for (int i = 0; i < map.nx(); ++i) {
      if (map(i, j) <= 0.0) {
        pot.state(i, j) = CellState::kForbidden;
      } else {
        pot.v(i, j) = v(i, j);
      }
    }
  }
  return pot;
}

struct Pixel {
  int r = 0;
  int g = 0;
  int b = 0;
  friend bool operator==(Pixel, Pixel) = default;
};

inline Pixel pixel(const render::RgbImage& image, int x, int y) {
  const std::size_t k = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                             static_cast<std::size_t>(x));
  return {image.rgb[k], image.rgb[k + 1], image.rgb[k + 2]};
}

inline double luminance(Pixel p) {
  return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
}

}  // namespace ghpf::render::test
