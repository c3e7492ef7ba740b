// SPDX-License-Identifier: Apache-2.0
// Terrain to P: elevation -> slope -> fitness for a ground vehicle (paper Sec. I, Fig. 10).
#pragma once

#include "ghpf/grid/grid.hpp"

namespace ghpf::maptools {

/// An elevation grid whose cells need not be square: `z` (metres, row 0 the SOUTH edge, its
/// geometry's resolution unused) with cells `dx` by `dy` metres.
struct ElevationGrid {
  Field<double> z;
  double dx = 1.0;  ///< cell width east-west, metres
  double dy = 1.0;  ///< cell height south-north, metres
};

/// Bilinear resampling onto square cells of `resolution` metres covering as many whole cells as
/// fit in the source extent (nx = floor(width / res), ny = floor(height / res)), origin (0, 0)
/// at the south-west corner. Values are taken at the new cell centres; the source values sit at
/// its cell centres, and points within half a source cell of the edge take the edge value.
/// Error(kUsage) for a non-positive resolution or one that leaves no cell.
Field<double> resample_bilinear(const ElevationGrid& dem, double resolution);

/// |grad z| (rise over run) at each cell centre by central differences, one-sided at the map
/// edge. Exact for a plane.
Field<double> slope(const Field<double>& elevation);

/// The fitness of a slope s for a ground vehicle:
///   P = exp(-(s / s0)^2) for s <= s_max,   P = 0 (forbidden) for s > s_max.
struct SlopeFitness {
  double s0 = 0.25;    ///< slope scale: P(s0) = 1/e
  double s_max = 0.5;  ///< steeper cells are forbidden
  /// 0: P as computed. N > 0: P rounded to the nearest multiple of 1/N (ties to even), with
  /// 1/N the smallest admissible value, so that forbidden cells stay exactly the steep ones
  /// (the demo map uses N = 100, the precision of a nav2 "scale" map).
  int levels = 0;
};

/// Slope to P cell by cell (Error(kUsage) for s0 <= 0, s_max < 0 or levels < 0).
FitnessMap slope_to_fitness(const Field<double>& slope, const SlopeFitness& params);

}  // namespace ghpf::maptools
