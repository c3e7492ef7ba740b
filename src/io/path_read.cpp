// SPDX-License-Identifier: Apache-2.0
// Paths in: the nav_msgs/Path-shaped JSON and the "x,y" CSV that path_io.cpp writes.
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/path_io.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double coordinate(const json& position, const char* key, std::size_t pose, const fs::path& file) {
  const auto it = position.find(key);
  if (it == position.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    detail::fail(
        ErrorCode::kFormat, file,
        "poses[" + std::to_string(pose) + "].pose.position." + key + " must be a finite number");
  }
  return it->get<double>();
}

std::vector<Vec2> read_json_path(const fs::path& file) {
  json doc;
  try {
    doc = json::parse(read_file(file));
  } catch (const json::exception& e) {
    // Not only parse_error: a number beyond double's range is an out_of_range (406).
    detail::fail(ErrorCode::kFormat, file, "invalid JSON: " + detail::json_error_text(e.what()));
  }
  if (!doc.is_object()) detail::fail(ErrorCode::kFormat, file, "expected a JSON object");
  if (const auto schema = doc.find("schema"); schema != doc.end() && *schema != "ghpf.path/1") {
    detail::fail(ErrorCode::kFormat, file, "key 'schema' must be \"ghpf.path/1\"");
  }
  const auto poses = doc.find("poses");
  if (poses == doc.end() || !poses->is_array()) {
    detail::fail(ErrorCode::kFormat, file, "expected an array 'poses'");
  }
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < poses->size(); ++k) {
    const json& pose = (*poses)[k];
    const json* position = nullptr;
    if (pose.is_object() && pose.contains("pose") && pose["pose"].is_object() &&
        pose["pose"].contains("position") && pose["pose"]["position"].is_object()) {
      position = &pose["pose"]["position"];
    }
    if (position == nullptr) {
      detail::fail(ErrorCode::kFormat, file,
                   "poses[" + std::to_string(k) + "] has no pose.position object");
    }
    points.push_back({coordinate(*position, "x", k, file), coordinate(*position, "y", k, file)});
  }
  return points;
}

std::vector<Vec2> read_csv_path(const fs::path& file) {
  const std::string text = read_file(file);
  std::vector<Vec2> points;
  long line_number = 0;
  for (const std::string_view raw : detail::split_lines(text)) {
    ++line_number;
    const std::string_view line = detail::trim(raw);
    if (line.empty() || (line_number == 1 && line == "x,y")) continue;
    const auto fields = detail::split_on(line, ',');
    const auto x =
        fields.size() == 2 ? detail::parse_double(detail::trim(fields[0])) : std::nullopt;
    const auto y =
        fields.size() == 2 ? detail::parse_double(detail::trim(fields[1])) : std::nullopt;
    if (!x || !y) {
      detail::fail_at(ErrorCode::kFormat, file, line_number,
                      "expected 'x,y' in metres, got '" + printable(line, kEchoBytes) + "'");
    }
    points.push_back({*x, *y});
  }
  return points;
}

}  // namespace

std::vector<Vec2> read_path(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<Vec2> points;
  if (ext == ".json") {
    points = read_json_path(path);
  } else if (ext == ".csv") {
    points = read_csv_path(path);
  } else {
    detail::fail(
        ErrorCode::kUsage, path,
        "cannot tell the path format from the extension '" + ext + "' (expected .json or .csv)");
  }
  if (points.empty()) detail::fail(ErrorCode::kFormat, path, "the path has no points");
  return points;
}

}  // namespace ghpf::io
