// SPDX-License-Identifier: Apache-2.0
// Writing paths as nav_msgs/Path-shaped JSON or CSV.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

/// {"schema": "ghpf.path/1", "header": {"frame_id": ...}, "poses": [{"header": {...}, "pose":
/// {"position": {x, y, z}, "orientation": {x, y, z, w}}}]}; orientation is the heading of the
/// path (yaw about z) at each pose. Written atomically.
void write_path_json(const std::filesystem::path& path, std::span<const Vec2> points,
                     const std::string& frame_id = "map");

/// The same document as text (indent -1: one line), for tools that embed it.
std::string path_json(std::span<const Vec2> points, const std::string& frame_id = "map",
                      int indent = -1);

/// "x,y" header then one line per point, metres. Written atomically.
void write_path_csv(const std::filesystem::path& path, std::span<const Vec2> points);

/// By extension: .json or .csv; Error(kUsage) otherwise.
void write_path(const std::filesystem::path& path, std::span<const Vec2> points,
                const std::string& frame_id = "map");

/// A path through a volume as the same nav_msgs/Path-shaped JSON, with z filled in; each
/// orientation turns the x axis onto the direction of the path there (yaw about z, then pitch
/// about the new y axis, nose down positive as in REP-103). Written atomically.
void write_path_json(const std::filesystem::path& path, std::span<const Vec3> points,
                     const std::string& frame_id = "map");

/// The same document as text (indent -1: one line), for tools that embed it.
std::string path_json(std::span<const Vec3> points, const std::string& frame_id = "map",
                      int indent = -1);

/// "x,y,z" header then one line per point, metres. Written atomically.
void write_path_csv(const std::filesystem::path& path, std::span<const Vec3> points);

/// By extension: .json or .csv; Error(kUsage) otherwise.
void write_path(const std::filesystem::path& path, std::span<const Vec3> points,
                const std::string& frame_id = "map");

/// Reads a path written by write_path (or any file of the same shape), by extension: .json
/// (schema "ghpf.path/1" or none; poses[].pose.position.{x, y}) or .csv (an optional "x,y"
/// header, then "x,y" lines). World metres. Error(kFormat) naming the file and the pose or line
/// for anything else, Error(kIo) if it cannot be read.
std::vector<Vec2> read_path(const std::filesystem::path& path);

}  // namespace ghpf::io
