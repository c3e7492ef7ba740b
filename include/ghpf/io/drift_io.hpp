// SPDX-License-Identifier: Apache-2.0
// Drift fields from files (.npy, .csv, NetCDF .nc) and generators, on the map's grid
// (docs/drift.md).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf::io {

struct DriftLoadOptions {
  /// NetCDF variable names of the east and north components; empty = the first of U/V, u/v,
  /// uwnd/vwnd, u10/v10, uo/vo, water_u/water_v, or eastward_*/northward_* standard names.
  std::string u_variable, v_variable;
  /// Index along the NetCDF variable's first leading dimension (time) [0]; further leading
  /// dimensions must have length 1.
  std::size_t time_index = 0;
  /// For a lon/lat source (NetCDF, CSV with lon/lat columns): the map's lower-left corner sits
  /// at (lon0, lat0) and its upper-right corner at (lon1, lat1), degrees, linear in between
  /// (plate carree). nullopt: the whole source grid.
  std::optional<std::array<double, 4>> region;
};

template <int D>
struct BasicLoadedDrift {
  BasicDriftField<D> field;  ///< on the map's (volume's) grid, m/s
  std::string kind;          ///< "uniform", "vortex", "random", "npy", "csv", "netcdf"
  std::string description;   ///< one line for reports, e.g. "vortex ccw 1 m/s"
};
using LoadedDrift = BasicLoadedDrift<2>;
using LoadedVolumeDrift = BasicLoadedDrift<3>;

/// SPEC is a generator (`uniform:U,V`, `vortex:ccw[:S]`, `vortex:cw[:S]`,
/// `random:SEED[:CORRELATION_M]`) or a file: `D.npy` (ny, nx, 2), `U.npy,V.npy` (two (ny, nx)),
/// `D.csv`, `D.nc`. Errors: kUsage for a malformed generator, kIo / kFormat for files,
/// kInvalidMap for NaN or infinite drift, kInvalidProblem for a source that does not cover the
/// map. Messages name the file.
LoadedDrift load_drift(std::string_view spec, const GridGeometry& map,
                       const DriftLoadOptions& options = {});

/// The drift of a volume: the generators `uniform:U,V,W` (m/s east, north, up), `vortex:ccw[:S]`,
/// `vortex:cw[:S]` (about the vertical axis, docs/drift.md), `random:SEED[:CORRELATION_M]`, or a
/// file `D.npy` of shape (nz, ny, nx, 3), [u_east, v_north, w_up] per voxel, on the volume's own
/// voxels (a ghpf.grid/1 sidecar, if any, must place it there: no resampling in 3D). The
/// gridded sources of a map (U.npy,V.npy, .csv, NetCDF) hold horizontal fields and the options
/// that place them (variables, time, region) do not apply: Error(kUsage), as is a generator of
/// the wrong arity. Otherwise the errors of the map's load_drift.
LoadedVolumeDrift load_drift(std::string_view spec, const VolumeGeometry& volume,
                             const DriftLoadOptions& options = {});

/// Writes the drift as float64 (ny, nx, 2), last axis [u_east, v_north] m/s, and its sidecar.
void write_drift_npy(const std::filesystem::path& path, const DriftField& drift);
/// Writes a volume's drift as float64 (nz, ny, nx, 3), [u_east, v_north, w_up] m/s, and its
/// sidecar (origin [x, y, z]): load_drift reads it back onto the same volume.
void write_drift_npy(const std::filesystem::path& path, const VolumeDriftField& drift);

}  // namespace ghpf::io
