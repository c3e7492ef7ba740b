// SPDX-License-Identifier: Apache-2.0
// Drift from CSV: a header, then one point of a full rectilinear grid per row (docs/drift.md).
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <string>

#include "drift_sources.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io::detail {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string_view s) {
  std::string out(trim(s));
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The accepted names of each column, lower case (docs/drift.md).
enum Column { kX, kY, kLon, kLat, kU, kV, kColumns };
const std::vector<std::vector<std::string>> kNames = {
    {"x", "x_m"},
    {"y", "y_m"},
    {"lon", "lon_dege", "longitude", "lon_deg"},
    {"lat", "lat_degn", "latitude", "lat_deg"},
    {"u", "u_east_mps", "u_mps", "u_east"},
    {"v", "v_north_mps", "v_mps", "v_north"},
};

std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::size_t position(const std::vector<double>& axis, double value) {
  return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), value) - axis.begin());
}

}  // namespace

DriftSource read_drift_csv(const fs::path& path) {
  const std::string text = read_file(path);
  const std::vector<std::string_view> lines = split_lines(text);
  if (lines.empty()) fail(ErrorCode::kFormat, path, "empty file; expected a header line");
  const auto header = split_on(lines[0], ',');
  std::vector<std::optional<std::size_t>> col(kColumns);
  for (std::size_t k = 0; k < header.size(); ++k) {
    const std::string name = lower(header[k]);
    for (int c = 0; c < kColumns; ++c) {
      const auto& names = kNames[static_cast<std::size_t>(c)];
      if (std::find(names.begin(), names.end(), name) != names.end()) col[c] = k;
    }
  }
  const bool world = col[kX] && col[kY];
  const bool geographic = col[kLon] && col[kLat];
  if (world == geographic || !col[kU] || !col[kV]) {
    fail_at(ErrorCode::kFormat, path, 1,
            "the header must name x,y (metres) or lon,lat (degrees), and u,v (m/s) columns, got '" +
                printable(lines[0], kEchoBytes) + "'");
  }
  const std::size_t cx = world ? *col[kX] : *col[kLon];
  const std::size_t cy = world ? *col[kY] : *col[kLat];
  struct Row {
    double x, y;
    Vec2 v;
  };
  std::vector<Row> rows;
  for (std::size_t n = 1; n < lines.size(); ++n) {
    if (trim(lines[n]).empty()) continue;
    const auto fields = split_on(lines[n], ',');
    auto value = [&](std::size_t c, const char* what) {
      if (c >= fields.size()) {
        fail_at(
            ErrorCode::kFormat, path, static_cast<long>(n + 1),
            std::string("no ") + what + " value (" + std::to_string(fields.size()) + " fields)");
      }
      const auto v = parse_double(trim(fields[c]));
      if (!v) {
        fail_at(ErrorCode::kFormat, path, static_cast<long>(n + 1),
                std::string(what) + " is not a finite number: '" + std::string(fields[c]) + "'");
      }
      return *v;
    };
    rows.push_back({value(cx, world ? "x" : "lon"),
                    value(cy, world ? "y" : "lat"),
                    {value(*col[kU], "u"), value(*col[kV], "v")}});
  }
  if (rows.empty()) fail(ErrorCode::kFormat, path, "no data rows after the header");
  DriftSource out;
  out.frame = world ? SourceFrame::kWorld : SourceFrame::kGeographic;
  std::vector<double> xs, ys;
  for (const Row& r : rows) {
    xs.push_back(r.x);
    ys.push_back(r.y);
  }
  out.grid.xs = sorted_unique(std::move(xs));
  out.grid.ys = sorted_unique(std::move(ys));
  const std::size_t nx = out.grid.xs.size();
  const std::size_t ny = out.grid.ys.size();
  if (rows.size() != nx * ny) {
    fail(ErrorCode::kFormat, path,
         std::to_string(rows.size()) + " points do not form a full grid of the " +
             std::to_string(nx) + " x and " + std::to_string(ny) + " y values they use");
  }
  out.grid.values.assign(nx * ny, Vec2{});
  std::vector<std::uint8_t> seen(nx * ny, 0);
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const std::size_t k = position(out.grid.ys, rows[n].y) * nx + position(out.grid.xs, rows[n].x);
    if (seen[k]) {
      fail(ErrorCode::kFormat, path,
           "the point (" + std::to_string(rows[n].x) + ", " + std::to_string(rows[n].y) +
               ") appears twice");
    }
    seen[k] = 1;
    out.grid.values[k] = rows[n].v;
  }
  if (!world) out.grid.x_period = longitude_period(out.grid.xs);
  return out;
}

}  // namespace ghpf::io::detail
