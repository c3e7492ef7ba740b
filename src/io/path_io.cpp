// SPDX-License-Identifier: Apache-2.0
// Paths out as nav_msgs/Path-shaped JSON or as "x,y" CSV.
#include "ghpf/io/path_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "ghpf/io/atomic_file.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

// ordered_json keeps the keys in the order written: "schema" first, position before orientation.
using json = nlohmann::ordered_json;

// Heading (yaw, radians) at each pose: the direction of the segment that leaves it. The last
// pose keeps the heading it arrived with; a repeated point (zero-length segment) keeps the
// heading before it, or takes the first real one at the start of the path.
std::vector<double> headings(std::span<const Vec2> points) {
  const std::size_t n = points.size();
  const auto segment_yaw = [&](std::size_t k) -> std::optional<double> {
    const Vec2 d = points[k + 1] - points[k];
    if (d.x == 0.0 && d.y == 0.0) return std::nullopt;
    return std::atan2(d.y, d.x);
  };
  std::optional<double> current;
  for (std::size_t k = 0; k + 1 < n && !current; ++k) current = segment_yaw(k);
  std::vector<double> out(n, current.value_or(0.0));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (const auto yaw = segment_yaw(k)) current = yaw;
    out[k] = current.value_or(0.0);
  }
  if (n >= 2) out[n - 1] = out[n - 2];
  return out;
}

std::string shortest(double v) {
  // Shortest text that reads back to the same double: exact and no longer than needed.
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), ec == std::errc{} ? end : buf.data());
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void write_path_json(const std::filesystem::path& path, std::span<const Vec2> points,
                     const std::string& frame_id) {
  const std::vector<double> yaw = headings(points);
  json poses = json::array();
  for (std::size_t k = 0; k < points.size(); ++k) {
    // A rotation by yaw about z as a unit quaternion (x, y, z, w).
    poses.push_back({
        {"header", {{"frame_id", frame_id}}},
        {"pose",
         {{"position", {{"x", points[k].x}, {"y", points[k].y}, {"z", 0.0}}},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw[k] / 2)}, {"w", std::cos(yaw[k] / 2)}}}}},
    });
  }
  const json doc = {
      {"schema", "ghpf.path/1"},
      {"header", {{"frame_id", frame_id}}},
      {"poses", std::move(poses)},
  };
  write_file_atomically(path, doc.dump(2) + "\n");
}

void write_path_csv(const std::filesystem::path& path, std::span<const Vec2> points) {
  std::string text = "x,y\n";
  for (const Vec2& p : points) text += shortest(p.x) + "," + shortest(p.y) + "\n";
  write_file_atomically(path, text);
}

void write_path(const std::filesystem::path& path, std::span<const Vec2> points,
                const std::string& frame_id) {
  const std::string ext = lower_extension(path);
  if (ext == ".json") return write_path_json(path, points, frame_id);
  if (ext == ".csv") return write_path_csv(path, points);
  detail::fail(
      ErrorCode::kUsage, path,
      "cannot tell the path format from the extension '" + ext + "' (expected .json or .csv)");
}

}  // namespace ghpf::io
