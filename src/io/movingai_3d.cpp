// SPDX-License-Identifier: Apache-2.0
// MovingAI .3dmap ("voxel X Y Z", then blocked voxels) and .3dscen files.
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/movingai3d.hpp"
#include "ghpf/limits.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

int coordinate(std::string_view text, const char* name, int extent, const fs::path& file,
               long line) {
  const auto value = detail::parse_int(text);
  if (!value || *value < 0 || (extent > 0 && *value >= extent)) {
    detail::fail_at(ErrorCode::kFormat, file, line,
                    std::string(name) + " '" + std::string(text) + "' is not a voxel coordinate" +
                        (extent > 0 ? " in 0.." + std::to_string(extent - 1) : std::string()));
  }
  return static_cast<int>(*value);
}

}  // namespace

FitnessVolume read_movingai_3dmap(const fs::path& path) {
  const std::string text = read_file(path);
  const auto lines = detail::split_lines(text);
  if (lines.empty()) detail::fail(ErrorCode::kFormat, path, "empty file, expected 'voxel X Y Z'");
  const auto header = detail::split_whitespace(lines[0]);
  if (header.size() != 4 || header[0] != "voxel") {
    detail::fail_at(
        ErrorCode::kFormat, path, 1,
        "expected the header 'voxel X Y Z', found '" + std::string(detail::trim(lines[0])) + "'");
  }
  std::int64_t size[3];
  for (int axis = 0; axis < 3; ++axis) {
    const auto value = detail::parse_int(header[1 + axis]);
    if (!value || *value <= 0) {
      detail::fail_at(ErrorCode::kFormat, path, 1,
                      "size '" + std::string(header[1 + axis]) + "' is not a positive integer");
    }
    size[axis] = *value;
  }
  check_volume_size(size[0], size[1], size[2], path.string());
  VolumeGeometry geometry;
  geometry.nx = static_cast<int>(size[0]);
  geometry.ny = static_cast<int>(size[1]);
  geometry.nz = static_cast<int>(size[2]);
  FitnessVolume p(geometry, 1.0);
  const char* names[3] = {"x", "y", "z"};
  for (std::size_t n = 1; n < lines.size(); ++n) {
    const long line_no = static_cast<long>(n) + 1;
    const auto fields = detail::split_whitespace(lines[n]);
    if (fields.empty()) continue;
    if (fields.size() != 3) {
      detail::fail_at(
          ErrorCode::kFormat, path, line_no,
          "expected a blocked voxel 'x y z', found " + std::to_string(fields.size()) + " fields");
    }
    VoxelIndex c;
    for (int axis = 0; axis < 3; ++axis) {
      c[axis] = coordinate(fields[static_cast<std::size_t>(axis)], names[axis],
                           geometry.extent(axis), path, line_no);
    }
    p[c] = 0.0;
  }
  return p;
}

VolumeScenario read_movingai_3dscen(const fs::path& path) {
  const std::string text = read_file(path);
  const auto lines = detail::split_lines(text);
  const auto version =
      lines.empty() ? std::vector<std::string_view>{} : detail::split_whitespace(lines[0]);
  if (version.size() != 2 || version[0] != "version" || version[1] != "1") {
    detail::fail_at(ErrorCode::kFormat, path, 1, "expected 'version 1'");
  }
  if (lines.size() < 2 || detail::trim(lines[1]).empty()) {
    detail::fail_at(ErrorCode::kFormat, path, 2, "expected the map file name");
  }
  VolumeScenario scen;
  scen.map = std::string(detail::trim(lines[1]));
  const char* names[6] = {"start x", "start y", "start z", "goal x", "goal y", "goal z"};
  for (std::size_t n = 2; n < lines.size(); ++n) {
    const long line_no = static_cast<long>(n) + 1;
    const auto f = detail::split_whitespace(lines[n]);
    if (f.empty()) continue;
    if (f.size() != 8) {
      detail::fail_at(ErrorCode::kFormat, path, line_no,
                      "expected 8 fields (sx sy sz gx gy gz optimal_length ratio), found " +
                          std::to_string(f.size()));
    }
    VolumeScenarioEntry e;
    e.line = line_no;
    for (int axis = 0; axis < 3; ++axis) {
      e.start[axis] = coordinate(f[static_cast<std::size_t>(axis)], names[axis], 0, path, line_no);
      e.goal[axis] =
          coordinate(f[static_cast<std::size_t>(3 + axis)], names[3 + axis], 0, path, line_no);
    }
    const auto length = detail::parse_double(f[6]);
    const auto ratio = detail::parse_double(f[7]);
    if (!length || *length < 0.0 || !ratio) {
      detail::fail_at(ErrorCode::kFormat, path, line_no,
                      "optimal length and ratio must be non-negative numbers");
    }
    e.optimal_length = *length;
    e.ratio = *ratio;
    scen.entries.push_back(e);
  }
  return scen;
}

}  // namespace ghpf::io
