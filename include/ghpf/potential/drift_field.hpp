// SPDX-License-Identifier: Apache-2.0
// The drift field Psi(x) of section IV: a velocity per cell, its generators and resampling.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf {

/// Psi(x): the drift (current, wind) per cell in m/s, x east, y north (z up in a volume), at the
/// cell centres: one template for maps and volumes, as Field itself.
template <int D>
using BasicDriftField = Field<Vec<D>, D>;
using DriftField = BasicDriftField<2>;
using VolumeDriftField = BasicDriftField<3>;

/// Throws Error(kInvalidMap) naming the first cell (voxel) whose drift is NaN or infinite.
template <int D>
void validate_drift(const BasicDriftField<D>& drift, std::string_view source = "drift");

/// Largest |Psi| over the field, m/s (0 for an empty field).
template <int D>
double max_speed(const BasicDriftField<D>& drift);

/// Psi at a world point (metres): bilinear (trilinear in a volume) between cell centres, the edge
/// values held constant in the outer half cells. Outside the grid: the nearest edge value.
template <int D>
Vec<D> drift_at(const BasicDriftField<D>& drift, const std::type_identity_t<Vec<D>>& point);

// ---- generators (docs/drift.md) ---------------------------------------------------------------

/// The same velocity everywhere (`uniform:U,V`, `uniform:U,V,W` in a volume).
template <int D>
BasicDriftField<D> uniform_drift(const Geometry<D>& geometry,
                                 const std::type_identity_t<Vec<D>>& velocity);

enum class Rotation { kCounterClockwise, kClockwise };

/// Solid-body rotation about the map centre c (`vortex:ccw[:S]`, `vortex:cw[:S]`, Fig. 20):
/// Psi(x) = (S / R) * (-(y - c_y), x - c_x) for ccw (the negative for cw), R half the shorter map
/// side, so |Psi| = S m/s on the inscribed circle, 0 at the centre. In a volume: the same
/// rotation about the vertical axis through the volume's centre (ccw seen from above), z
/// component 0, R half the shorter horizontal side: every layer turns like the map.
template <int D>
BasicDriftField<D> vortex_drift(const Geometry<D>& geometry, Rotation rotation,
                                double strength = 1.0);

/// Smoothed noise (`random:SEED[:L]`, Fig. 21, 24): independent standard normal components per
/// cell (mt19937_64 seeded with `seed`, Box-Muller; drawn cell by cell, x then y (then z)),
/// convolved with a Gaussian of standard deviation L / 2 along every axis (so the correlation
/// between points r apart is exp(-r^2 / L^2)), then scaled so that the largest |Psi| is 1 m/s.
/// `correlation_m` <= 0 takes default_correlation_length.
template <int D>
BasicDriftField<D> random_drift(const Geometry<D>& geometry, std::uint64_t seed,
                                double correlation_m);

/// A tenth of the shorter map side, metres: a few eddies across the map, as in Fig. 21. In a
/// volume, of the shorter horizontal side (as the vortex's R): the eddies of a layer.
template <int D>
double default_correlation_length(const Geometry<D>& geometry);

/// Separable Gaussian convolution of an nx x ny row-major array, standard deviation
/// `sigma_cells`, kernel truncated at 3 sigma and normalised, mirrored at the edges.
std::vector<double> gaussian_smooth(std::span<const double> values, int nx, int ny,
                                    double sigma_cells);
/// The same along every axis of a grid's C-order array (x first, then y, then z).
template <int D>
std::vector<double> gaussian_smooth(std::span<const double> values, const Geometry<D>& geometry,
                                    double sigma_cells);

// ---- resampling a gridded source onto the map ---------------------------------------------------
// Maps only: the gridded sources (NetCDF, CSV, a coarse .npy) are horizontal fields of (east,
// north); a volume takes its drift on its own voxels (io::load_drift, docs/drift.md "In 3D").

/// A vector field sampled on a rectilinear (tensor-product) set of points, e.g. a NetCDF or CSV
/// grid. Axes strictly increasing; `x_period` > 0 means x wraps with that period (longitude).
struct SampledDrift {
  std::vector<double> xs;
  std::vector<double> ys;
  std::vector<Vec2> values;  ///< ys.size() rows of xs.size(), row 0 at ys[0]; m/s east, north
  double x_period = 0.0;
};

/// Source coordinate = offset + scale * world coordinate, per axis (an affine placement: the
/// identity for metre grids, a linear lon/lat box for geographic ones).
struct AxisMap {
  double offset = 0.0;
  double scale = 1.0;
  double operator()(double world) const { return offset + scale * world; }
};

/// Samples `source` at every map cell centre, bilinearly in source coordinates. A centre up to
/// half an edge spacing beyond the outer samples takes the edge value; farther out is
/// Error(kInvalidProblem) naming `what`. The vectors are copied unchanged (east stays east).
DriftField resample_drift(const SampledDrift& source, const GridGeometry& map, AxisMap x, AxisMap y,
                          std::string_view what);

/// Checks a sampled source: axes non-empty, finite and strictly increasing, values finite and of
/// the right count. Error(kFormat) / (kInvalidMap for values) naming `what`.
void validate_sampled_drift(const SampledDrift& source, std::string_view what);

}  // namespace ghpf
