// SPDX-License-Identifier: Apache-2.0
// `--drift SPEC`: a generator or a file, onto the map's grid; and writing the drift used.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "drift_sources.hpp"
#include "file_extension.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/drift_io.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/printable.hpp"
#include "text_parse.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void bad_spec(std::string_view spec, const std::string& why) {
  throw Error(ErrorCode::kUsage, "--drift '" + printable(spec, kEchoBytes) + "': " + why);
}

double number(std::string_view spec, std::string_view text, const char* what) {
  const auto v = detail::parse_double(detail::trim(text));
  if (!v)
    bad_spec(spec,
             std::string(what) + " must be a number, got '" + printable(text, kEchoBytes) + "'");
  return *v;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// One velocity component per axis: U, V on a map, U, V, W in a volume.
template <int D>
BasicLoadedDrift<D> uniform(std::string_view spec, std::string_view args, const Geometry<D>& map) {
  const auto parts = detail::split_on(args, ',');
  if (parts.size() != std::size_t{D}) {
    bad_spec(spec, D == 2 ? "expected uniform:U,V (m/s east, north)"
                          : "expected uniform:U,V,W in a volume (m/s east, north, up)");
  }
  constexpr const char* kNames[] = {"U", "V", "W"};
  Vec<D> v{};
  std::string text;
  for (int axis = 0; axis < D; ++axis) {
    v[axis] = number(spec, parts[static_cast<std::size_t>(axis)], kNames[axis]);
    text += (axis > 0 ? ", " : "") + fmt(v[axis]);
  }
  return {uniform_drift(map, v), "uniform", "uniform (" + text + ") m/s"};
}

template <int D>
BasicLoadedDrift<D> vortex(std::string_view spec, std::string_view args, const Geometry<D>& map) {
  const auto parts = detail::split_on(args, ':');
  if (parts.empty() || parts.size() > 2 || (parts[0] != "ccw" && parts[0] != "cw")) {
    bad_spec(spec, "expected vortex:ccw[:STRENGTH] or vortex:cw[:STRENGTH]");
  }
  const double strength = parts.size() == 2 ? number(spec, parts[1], "STRENGTH") : 1.0;
  if (!(strength > 0.0)) bad_spec(spec, "STRENGTH must be positive (m/s)");
  const Rotation r = parts[0] == "ccw" ? Rotation::kCounterClockwise : Rotation::kClockwise;
  return {vortex_drift(map, r, strength), "vortex",
          "vortex " + std::string(parts[0]) + " " + fmt(strength) + " m/s"};
}

template <int D>
BasicLoadedDrift<D> random(std::string_view spec, std::string_view args, const Geometry<D>& map) {
  const auto parts = detail::split_on(args, ':');
  if (parts.empty() || parts.size() > 2) bad_spec(spec, "expected random:SEED[:CORRELATION_M]");
  const auto seed = detail::parse_int(detail::trim(parts[0]));
  if (!seed || *seed < 0) bad_spec(spec, "SEED must be a non-negative integer");
  double length = 0.0;
  if (parts.size() == 2) {
    length = number(spec, parts[1], "CORRELATION_M");
    if (!(length > 0.0)) bad_spec(spec, "CORRELATION_M must be positive (metres)");
  } else {
    length = default_correlation_length(map);
  }
  return {random_drift(map, static_cast<std::uint64_t>(*seed), length), "random",
          "random seed " + std::to_string(*seed) + ", correlation " + fmt(length) + " m"};
}

using ghpf::io::detail::lower_extension;

LoadedDrift from_file(std::string_view spec, const GridGeometry& map,
                      const DriftLoadOptions& options) {
  const std::string text(spec);
  const auto comma = text.find(',');
  detail::DriftSource source;
  std::string kind;
  if (comma != std::string::npos) {
    const fs::path u = text.substr(0, comma);
    const fs::path v = text.substr(comma + 1);
    if (lower_extension(u) != ".npy" || lower_extension(v) != ".npy") {
      bad_spec(spec, "two files must be U.npy,V.npy");
    }
    source = detail::read_drift_npy(u, &v, map);
    kind = "npy";
  } else {
    const fs::path file = text;
    const std::string ext = lower_extension(file);
    if (ext == ".npy") {
      source = detail::read_drift_npy(file, nullptr, map);
      kind = "npy";
    } else if (ext == ".csv") {
      source = detail::read_drift_csv(file);
      kind = "csv";
    } else if (ext == ".nc" || ext == ".nc4" || ext == ".cdf") {
      source = detail::read_drift_netcdf(file, options);
      kind = "netcdf";
    } else {
      bad_spec(spec, "not a generator (uniform:, vortex:, random:) nor a .npy, .csv or .nc file");
    }
  }
  DriftField field = detail::place_on_map(source, map, options, text);
  validate_drift(field, text);
  return {std::move(field), kind, text};
}

// A generator's drift, or nullopt when the spec names none (a file).
template <int D>
std::optional<BasicLoadedDrift<D>> generated(std::string_view spec, const Geometry<D>& grid) {
  const auto colon = spec.find(':');
  const std::string_view head = spec.substr(0, colon);
  if (colon != std::string_view::npos) {
    const std::string_view args = spec.substr(colon + 1);
    if (head == "uniform") return uniform(spec, args, grid);
    if (head == "vortex") return vortex(spec, args, grid);
    if (head == "random") return random(spec, args, grid);
  }
  return std::nullopt;
}

LoadedVolumeDrift volume_file(std::string_view spec, const VolumeGeometry& volume,
                              const DriftLoadOptions& options) {
  const std::string text(spec);
  if (!options.u_variable.empty() || !options.v_variable.empty() || options.time_index != 0 ||
      options.region) {
    bad_spec(spec,
             "--drift-vars, --drift-time and --drift-region place a map's NetCDF or CSV "
             "drift; a volume's drift is a (nz, ny, nx, 3) .npy on its voxels");
  }
  if (text.find(',') != std::string::npos || lower_extension(text) != ".npy") {
    bad_spec(spec,
             "a volume's drift is a generator (uniform:U,V,W, vortex:, random:) or one "
             "(nz, ny, nx, 3) .npy file; U.npy,V.npy, .csv and NetCDF are 2D sources");
  }
  VolumeDriftField field = detail::read_volume_drift_npy(text, volume);
  validate_drift(field, text);
  return {std::move(field), "npy", text};
}

}  // namespace

LoadedDrift load_drift(std::string_view spec, const GridGeometry& map,
                       const DriftLoadOptions& options) {
  if (std::optional<LoadedDrift> drift = generated(spec, map)) return std::move(*drift);
  return from_file(spec, map, options);
}

LoadedVolumeDrift load_drift(std::string_view spec, const VolumeGeometry& volume,
                             const DriftLoadOptions& options) {
  if (std::optional<LoadedVolumeDrift> drift = generated(spec, volume)) return std::move(*drift);
  return volume_file(spec, volume, options);
}

void write_drift_npy(const fs::path& path, const DriftField& drift) {
  const GridGeometry& g = drift.geometry();
  std::vector<double> data;
  data.reserve(2 * drift.size());
  for (const Vec2 v : drift.values()) {
    data.push_back(v.x);
    data.push_back(v.y);
  }
  const std::vector<std::size_t> shape = {static_cast<std::size_t>(g.ny),
                                          static_cast<std::size_t>(g.nx), 2};
  write_npy(path, data, shape);
  write_grid_sidecar(path, g, shape, "drift Psi at cell centres, [u_east, v_north]", "m/s");
}

void write_drift_npy(const fs::path& path, const VolumeDriftField& drift) {
  const VolumeGeometry& g = drift.geometry();
  std::vector<double> data;
  data.reserve(3 * drift.size());
  for (const Vec3& v : drift.values()) {
    data.insert(data.end(), {v.x, v.y, v.z});
  }
  const std::vector<std::size_t> shape = {static_cast<std::size_t>(g.nz),
                                          static_cast<std::size_t>(g.ny),
                                          static_cast<std::size_t>(g.nx), 3};
  write_npy(path, data, shape);
  write_volume_sidecar(path, g, shape, "drift Psi at voxel centres, [u_east, v_north, w_up]",
                       "m/s");
}

namespace detail {

DriftField place_on_map(const DriftSource& source, const GridGeometry& map,
                        const DriftLoadOptions& options, const std::string& what) {
  if (source.frame == SourceFrame::kWorld) {
    if (options.region) {
      throw Error(ErrorCode::kUsage,
                  "--drift-region applies to lon/lat sources; '" + what + "' is in metres");
    }
    return resample_drift(source.grid, map, {}, {}, what);
  }
  // Lon/lat: the map's extent spans the region linearly (plate carree); by default the whole
  // source (all 360 degrees of a periodic longitude).
  const SampledDrift& s = source.grid;
  std::array<double, 4> box{s.xs.front(), s.ys.front(),
                            s.x_period > 0.0 ? s.xs.front() + s.x_period : s.xs.back(),
                            s.ys.back()};
  if (options.region) box = *options.region;
  if (!(box[2] > box[0]) || !(box[3] > box[1])) {
    throw Error(ErrorCode::kUsage,
                "--drift-region: expected LON0,LAT0,LON1,LAT1 with LON1 > "
                "LON0 and LAT1 > LAT0");
  }
  const Vec2 lo = map.lower_corner();
  const Vec2 hi = map.upper_corner();
  const double sx = (box[2] - box[0]) / (hi.x - lo.x);
  const double sy = (box[3] - box[1]) / (hi.y - lo.y);
  return resample_drift(s, map, {box[0] - sx * lo.x, sx}, {box[1] - sy * lo.y, sy}, what);
}

}  // namespace detail
}  // namespace ghpf::io
