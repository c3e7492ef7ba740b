// SPDX-License-Identifier: Apache-2.0
// The JSON sidecar beside an .npy grid: {"schema": "ghpf.grid/1", "resolution", "origin", ...}.
#include "grid_sidecar.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/npy.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kSchema = "ghpf.grid/1";
constexpr const char* kLayout =
    "C order, a[j][i] (and a[j][i][k] for vectors), row j = 0 at the south edge";
constexpr const char* kVolumeLayout =
    "C order, a[k][j][i] (and a[k][j][i][c] for vectors), layer k = 0 at the bottom, row j = 0 "
    "at the south edge";

double finite_number(const json& doc, const char* key, const fs::path& file) {
  const auto it = doc.find(key);
  if (it == doc.end())
    detail::fail(ErrorCode::kFormat, file, std::string("missing key '") + key + "'");
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    detail::fail(ErrorCode::kFormat, file,
                 std::string("key '") + key + "' must be a finite number");
  }
  return it->get<double>();
}

}  // namespace

fs::path sidecar_path(const fs::path& npy) {
  fs::path out = npy;
  out += ".json";
  return out;
}

void write_grid_sidecar(const fs::path& npy, const GridGeometry& geometry,
                        const std::vector<std::size_t>& shape, const std::string& quantity,
                        const std::string& units) {
  // ordered_json keeps "schema" first and the keys in the order documented.
  const nlohmann::ordered_json doc = {
      {"schema", kSchema},
      {"resolution", geometry.resolution},
      {"origin", {geometry.origin.x, geometry.origin.y}},
      {"shape", shape},
      {"layout", kLayout},
      {"quantity", quantity},
      {"units", units},
  };
  write_file_atomically(sidecar_path(npy), doc.dump(2) + "\n");
}

void write_volume_sidecar(const fs::path& npy, const VolumeGeometry& geometry,
                          const std::vector<std::size_t>& shape, const std::string& quantity,
                          const std::string& units) {
  const nlohmann::ordered_json doc = {
      {"schema", kSchema},
      {"resolution", geometry.resolution},
      {"origin", {geometry.origin.x, geometry.origin.y, geometry.origin.z}},
      {"shape", shape},
      {"layout", kVolumeLayout},
      {"quantity", quantity},
      {"units", units},
  };
  write_file_atomically(sidecar_path(npy), doc.dump(2) + "\n");
}

namespace detail {

namespace {

struct Placement {
  double resolution = 1.0;
  std::vector<double> origin;
};

// The sidecar of `npy`, checked, with an origin of `dims` numbers (2 for maps, 3 for volumes).
std::optional<Placement> read_placement(const fs::path& npy, const std::vector<std::size_t>& shape,
                                        std::size_t dims) {
  const fs::path file = sidecar_path(npy);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  json doc;
  try {
    doc = json::parse(read_file(file));
  } catch (const json::exception& e) {
    // Not only parse_error: a number beyond double's range is an out_of_range (406).
    fail(ErrorCode::kFormat, file, "invalid JSON: " + detail::json_error_text(e.what()));
  }
  if (!doc.is_object()) fail(ErrorCode::kFormat, file, "expected a JSON object");
  const auto schema = doc.find("schema");
  if (schema == doc.end() || !schema->is_string() || schema->get<std::string>() != kSchema) {
    fail(ErrorCode::kFormat, file, std::string("key 'schema' must be \"") + kSchema + "\"");
  }
  Placement placement;
  placement.resolution = finite_number(doc, "resolution", file);
  if (!(placement.resolution > 0.0)) {
    fail(ErrorCode::kInvalidMap, file, "key 'resolution' must be positive (metres per cell)");
  }
  const auto origin = doc.find("origin");
  bool numbers = origin != doc.end() && origin->is_array() && origin->size() == dims;
  for (std::size_t k = 0; numbers && k < dims; ++k) numbers = (*origin)[k].is_number();
  if (!numbers) {
    fail(ErrorCode::kFormat, file,
         dims == 2 ? "key 'origin' must be [x, y] in metres"
                   : "key 'origin' must be [x, y, z] in metres");
  }
  for (std::size_t k = 0; k < dims; ++k) {
    placement.origin.push_back((*origin)[k].get<double>());
    if (!std::isfinite(placement.origin.back())) {
      fail(ErrorCode::kInvalidMap, file, "key 'origin' must hold finite numbers");
    }
  }
  if (const auto given = doc.find("shape"); given != doc.end()) {
    bool same = given->is_array() && given->size() == shape.size();
    for (std::size_t k = 0; same && k < shape.size(); ++k) {
      same = (*given)[k].is_number_unsigned() && (*given)[k].get<std::size_t>() == shape[k];
    }
    if (!same) {
      fail(ErrorCode::kFormat, file,
           "key 'shape' " + given->dump() + " does not match the array's shape");
    }
  }
  return placement;
}

}  // namespace

std::optional<GridPlacement> read_grid_sidecar(const fs::path& npy,
                                               const std::vector<std::size_t>& shape) {
  const auto placement = read_placement(npy, shape, 2);
  if (!placement) return std::nullopt;
  return GridPlacement{placement->resolution, {placement->origin[0], placement->origin[1]}};
}

std::optional<VolumePlacement> read_volume_sidecar(const fs::path& npy,
                                                   const std::vector<std::size_t>& shape) {
  const auto placement = read_placement(npy, shape, 3);
  if (!placement) return std::nullopt;
  return VolumePlacement{placement->resolution,
                         {placement->origin[0], placement->origin[1], placement->origin[2]}};
}

}  // namespace detail
}  // namespace ghpf::io
