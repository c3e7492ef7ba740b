// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/dem.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/limits.hpp"
#include "grid_sidecar.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double number(const json& doc, const char* key, const fs::path& file) {
  const auto it = doc.find(key);
  if (it == doc.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    detail::fail(ErrorCode::kFormat, file, std::string("key '") + key + "' must be a number");
  }
  return it->get<double>();
}

// WGS84 lengths of one degree of latitude and of longitude at latitude lat_deg (the series of
// the usual geodesy tables), metres.
void metres_per_degree(double lat_deg, double& m_lat, double& m_lon) {
  const double phi = lat_deg * (std::numbers::pi / 180.0);  // as Python's math.radians
  m_lat = 111132.954 - 559.822 * std::cos(2 * phi) + 1.175 * std::cos(4 * phi);
  m_lon = 111412.84 * std::cos(phi) - 93.5 * std::cos(3 * phi);
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The cells and the whole extent must have a finite, positive size in metres: `ghpf map terrain`
// resamples over that extent. `file` and `source` name what set the cell size.
void check_extent(const Dem& dem, ErrorCode code, const fs::path& file, const char* source) {
  const double width = dem.dx * dem.z.nx();
  const double height = dem.dy * dem.z.ny();
  if (!(dem.dx > 0.0 && dem.dy > 0.0 && std::isfinite(width) && std::isfinite(height))) {
    detail::fail(code, file,
                 "cells of " + number_text(dem.dx) + " x " + number_text(dem.dy) + " m (from " +
                     source + ") make no finite, positive extent");
  }
}

}  // namespace

Dem read_dem(const fs::path& npy, const std::optional<fs::path>& georef,
             std::optional<double> resolution) {
  const NpyArray a = read_npy(npy);
  if (a.shape.size() != 2) {
    detail::fail(ErrorCode::kFormat, npy, "an elevation model must be a 2-D (rows, cols) array");
  }
  const auto rows = static_cast<std::int64_t>(a.shape[0]);
  const auto cols = static_cast<std::int64_t>(a.shape[1]);
  check_grid_size(cols, rows, npy.string());
  for (std::size_t k = 0; k < a.data.size(); ++k) {
    if (!std::isfinite(a.data[k])) {
      detail::fail(ErrorCode::kInvalidMap, npy,
                   "elevation " + std::to_string(k) + " (C order) is not finite");
    }
  }
  Dem dem;
  GridGeometry g;
  g.nx = static_cast<int>(cols);
  g.ny = static_cast<int>(rows);
  dem.z = Field<double>(g);
  if (georef) {
    json doc;
    try {
      doc = json::parse(read_file(*georef));
    } catch (const json::exception& e) {
      // Not only parse_error: a number beyond double's range is an out_of_range (406).
      detail::fail(ErrorCode::kFormat, *georef,
                   "invalid JSON: " + detail::json_error_text(e.what()));
    }
    if (!doc.is_object()) detail::fail(ErrorCode::kFormat, *georef, "expected a JSON object");
    const auto shape = doc.find("shape_rows_cols");
    if (shape == doc.end() || *shape != json::array({rows, cols})) {
      detail::fail(ErrorCode::kFormat, *georef,
                   "'shape_rows_cols' does not match " + npy.string() + " (" +
                       std::to_string(rows) + " x " + std::to_string(cols) + ")");
    }
    // Matplotlib's naming: "ymin" is the latitude of row 0, the NORTH edge.
    const double lat_north = number(doc, "ymin", *georef);
    const double lat_south = number(doc, "ymax", *georef);
    // A degree of longitude has no length at a pole (and a negative one past it), so the mean
    // latitude must lie strictly between them; cells beyond the float range are no DEM either.
    if (!(std::abs(lat_north) <= 90.0 && std::abs(lat_south) <= 90.0 &&
          std::abs(lat_north + lat_south) < 180.0)) {
      detail::fail(ErrorCode::kFormat, *georef,
                   "'ymin' and 'ymax' must be latitudes in [-90, 90] whose mean is not a pole");
    }
    const double dx_deg = number(doc, "dx", *georef);
    const double dy_deg = number(doc, "dy", *georef);
    if (!(dx_deg > 0.0 && dy_deg > 0.0)) {
      detail::fail(ErrorCode::kFormat, *georef, "'dx' and 'dy' must be positive degrees");
    }
    double m_lat = 0.0, m_lon = 0.0;
    metres_per_degree(0.5 * (lat_north + lat_south), m_lat, m_lon);
    dem.dx = dx_deg * m_lon;
    dem.dy = dy_deg * m_lat;
    check_extent(dem, ErrorCode::kFormat, *georef, "'dx' and 'dy'");
    for (std::int64_t r = 0; r < rows; ++r) {  // row 0 north in the file, south in memory
      for (std::int64_t c = 0; c < cols; ++c) {
        dem.z(static_cast<int>(c), static_cast<int>(rows - 1 - r)) =
            a.data[static_cast<std::size_t>(r * cols + c)];
      }
    }
    return dem;
  }
  dem.z.storage() = a.data;  // a ghpf .npy: row 0 south already
  const auto placement = detail::read_grid_sidecar(npy, a.shape);
  if (resolution) {
    dem.dx = dem.dy = *resolution;
  } else if (placement) {
    dem.dx = dem.dy = placement->resolution;
  } else {
    detail::fail(ErrorCode::kUsage, npy,
                 "no sidecar places this elevation model: give its cell size (--dem-resolution) "
                 "or a georeference (--georef)");
  }
  if (placement) dem.origin = placement->origin;
  if (resolution) {
    check_extent(dem, ErrorCode::kUsage, npy, "--dem-resolution");
  } else {
    check_extent(dem, ErrorCode::kFormat, sidecar_path(npy), "'resolution'");
  }
  return dem;
}

}  // namespace ghpf::io
