// SPDX-License-Identifier: Apache-2.0
// Internal: the drift file readers, each to a sampled grid placed in metres or in lon/lat.
#pragma once

#include <cmath>
#include <filesystem>
#include <vector>

#include "ghpf/io/drift_io.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf::io::detail {

/// Where a sampled source lives: world metres (the map's frame) or degrees (x = longitude east,
/// y = latitude north).
enum class SourceFrame { kWorld, kGeographic };

struct DriftSource {
  SampledDrift grid;
  SourceFrame frame = SourceFrame::kWorld;
};

/// 360 if increasing longitudes of mean spacing d span 360 - d (a global grid that wraps), else 0.
inline double longitude_period(const std::vector<double>& lons) {
  if (lons.size() < 3) return 0.0;
  const double span = lons.back() - lons.front();
  const double d = span / double(lons.size() - 1);
  return std::fabs(span + d - 360.0) < 1e-3 * d ? 360.0 : 0.0;
}

/// `.npy` of shape (ny, nx, 2), or two (ny, nx) arrays. Placed by a ghpf.grid/1 sidecar if the
/// (first) file has one, else over the map's extent (the map's own cells if the shape matches).
DriftSource read_drift_npy(const std::filesystem::path& u_or_both,
                           const std::filesystem::path* v_file, const GridGeometry& map);

/// A volume's drift: one `.npy` of shape (nz, ny, nx, 3) on the volume's own voxels (its sidecar,
/// if any, must agree). Error(kFormat) for another rank or last axis, kInvalidProblem for a
/// shape or placement other than the volume's.
VolumeDriftField read_volume_drift_npy(const std::filesystem::path& path,
                                       const VolumeGeometry& volume);

/// CSV with a header naming x,y (metres) or lon,lat (degrees) and u,v (m/s) columns, one row per
/// point of a full rectilinear grid, any order.
DriftSource read_drift_csv(const std::filesystem::path& path);

/// NetCDF (classic or netCDF-4) through libnetcdf's C API.
DriftSource read_drift_netcdf(const std::filesystem::path& path, const DriftLoadOptions& options);

/// Resamples the source onto the map (bilinear, AxisMap placement; docs/drift.md).
DriftField place_on_map(const DriftSource& source, const GridGeometry& map,
                        const DriftLoadOptions& options, const std::string& what);

}  // namespace ghpf::io::detail
