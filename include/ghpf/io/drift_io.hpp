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

struct LoadedDrift {
  DriftField field;         ///< on the map's grid, m/s
  std::string kind;         ///< "uniform", "vortex", "random", "npy", "csv", "netcdf"
  std::string description;  ///< one line for reports, e.g. "vortex ccw 1 m/s"
};

/// SPEC is a generator (`uniform:U,V`, `vortex:ccw[:S]`, `vortex:cw[:S]`,
/// `random:SEED[:CORRELATION_M]`) or a file: `D.npy` (ny, nx, 2), `U.npy,V.npy` (two (ny, nx)),
/// `D.csv`, `D.nc`. Errors: kUsage for a malformed generator, kIo / kFormat for files,
/// kInvalidMap for NaN or infinite drift, kInvalidProblem for a source that does not cover the
/// map. Messages name the file.
LoadedDrift load_drift(std::string_view spec, const GridGeometry& map,
                       const DriftLoadOptions& options = {});

/// Writes the drift as float64 (ny, nx, 2), last axis [u_east, v_north] m/s, and its sidecar.
void write_drift_npy(const std::filesystem::path& path, const DriftField& drift);

}  // namespace ghpf::io
