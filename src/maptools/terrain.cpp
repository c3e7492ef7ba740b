// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ghpf/error.hpp"
#include "ghpf/limits.hpp"

namespace ghpf::maptools {

Field<double> resample_bilinear(const ElevationGrid& dem, double resolution) {
  const int cols = dem.z.nx();
  const int rows = dem.z.ny();
  if (cols < 2 || rows < 2) throw Error(ErrorCode::kUsage, "terrain: the DEM needs 2 x 2 cells");
  if (!(dem.dx > 0.0 && dem.dy > 0.0 && std::isfinite(dem.dx) && std::isfinite(dem.dy))) {
    throw Error(ErrorCode::kUsage, "terrain: DEM cell sizes must be positive");
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw Error(ErrorCode::kUsage, "terrain: --resolution must be a positive number");
  }
  const double width = cols * dem.dx;
  const double height = rows * dem.dy;
  const double nx_cells = std::floor(width / resolution);
  const double ny_cells = std::floor(height / resolution);
  if (nx_cells < 1 || ny_cells < 1) {
    throw Error(ErrorCode::kUsage, "terrain: --resolution is larger than the DEM");
  }
  // A side beyond any grid would overflow the conversion to an integer (undefined behaviour):
  // refused here, in doubles; the rest by the cell limit.
  if (!(nx_cells <= 0x1p31 && ny_cells <= 0x1p31)) {
    std::ostringstream what;
    what << "terrain: --resolution " << resolution << " m over the DEM's " << width << " x "
         << height << " m makes a grid of " << nx_cells << " x " << ny_cells
         << " cells, beyond any that fits in memory";
    throw Error(ErrorCode::kTooLarge, what.str());
  }
  check_grid_size(static_cast<std::int64_t>(nx_cells), static_cast<std::int64_t>(ny_cells),
                  "terrain: the resampled grid");
  GridGeometry g;
  g.nx = static_cast<int>(nx_cells);
  g.ny = static_cast<int>(ny_cells);
  g.resolution = resolution;
  Field<double> h(g);
  const auto& z = dem.z;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double x = (i + 0.5) * resolution;
      const double y = (j + 0.5) * resolution;
      // Source coordinates in cells: u east from the west edge, v SOUTH from the north edge
      // (the order of the operations is that of the retired scripts/make_terrain_map.py, so the
      // committed maps/jacksboro is reproduced bit for bit).
      const double u = std::min(std::max(x / dem.dx - 0.5, 0.0), cols - 1.0);
      const double v = std::min(std::max((height - y) / dem.dy - 0.5, 0.0), rows - 1.0);
      const int c0 = std::min(static_cast<int>(u), cols - 2);
      const int r0 = std::min(static_cast<int>(v), rows - 2);  // counted from the north
      const double fu = u - c0;
      const double fv = v - r0;
      const int north = rows - 1 - r0;  // the same rows counted from the south
      const int south = north - 1;
      h(i, j) = (1 - fu) * (1 - fv) * z(c0, north) + fu * (1 - fv) * z(c0 + 1, north) +
                (1 - fu) * fv * z(c0, south) + fu * fv * z(c0 + 1, south);
    }
  }
  return h;
}

Field<double> slope(const Field<double>& elevation) {
  const GridGeometry& g = elevation.geometry();
  const double res = g.resolution;
  Field<double> s(g);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, g.nx - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, g.ny - 1);
      // A one-cell-wide map has no slope along that axis.
      const double gx = i1 > i0 ? (elevation(i1, j) - elevation(i0, j)) / ((i1 - i0) * res) : 0.0;
      const double gy = j1 > j0 ? (elevation(i, j1) - elevation(i, j0)) / ((j1 - j0) * res) : 0.0;
      s(i, j) = std::hypot(gx, gy);
    }
  }
  return s;
}

FitnessMap slope_to_fitness(const Field<double>& slope, const SlopeFitness& params) {
  if (!(params.s0 > 0.0) || !std::isfinite(params.s0)) {
    throw Error(ErrorCode::kUsage, "terrain: --s0 must be a positive number");
  }
  if (!(params.s_max >= 0.0)) throw Error(ErrorCode::kUsage, "terrain: --s-max must be >= 0");
  if (params.levels < 0) throw Error(ErrorCode::kUsage, "terrain: --levels must be >= 0");
  FitnessMap p(slope.geometry());
  const double n = params.levels;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double s = slope.storage()[k];
    if (!(s <= params.s_max)) continue;  // too steep (or NaN): forbidden, P = 0
    double value = std::exp(-std::pow(s / params.s0, 2.0));
    // nearbyint rounds ties to even, as Python's round() in the script this replaces.
    if (params.levels > 0) value = std::max(1.0 / n, std::nearbyint(n * value) / n);
    p.storage()[k] = value;
  }
  return p;
}

}  // namespace ghpf::maptools
