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

#include "file_extension.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

// ordered_json keeps the keys in the order written: "schema" first, position before orientation.
using OrderedJson = nlohmann::ordered_json;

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

using ghpf::io::detail::lower_extension;

// The unit quaternion (x, y, z, w) of each pose. In 2D a rotation by the heading about z, kept
// as the yaw alone so that x and y are exactly 0.
std::vector<std::array<double, 4>> orientations(std::span<const Vec2> points) {
  const std::vector<double> yaw = headings(points);
  std::vector<std::array<double, 4>> out;
  out.reserve(yaw.size());
  for (const double a : yaw) out.push_back({0.0, 0.0, std::sin(a / 2), std::cos(a / 2)});
  return out;
}

// In 3D the rotation that turns the x axis onto the direction of each segment: yaw about z, then
// pitch about the new y axis. A zero-length segment keeps the previous direction, as in 2D; the
// last pose keeps the one it arrived with.
std::vector<std::array<double, 4>> orientations(std::span<const Vec3> points) {
  const std::size_t n = points.size();
  std::vector<std::optional<Vec3>> dirs;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Vec3 d = points[k + 1] - points[k];
    dirs.push_back(norm(d) > 0.0 ? std::optional<Vec3>(d) : std::nullopt);
  }
  std::optional<Vec3> current;
  for (const auto& d : dirs) {
    if (d) {
      current = d;
      break;
    }
  }
  std::vector<std::array<double, 4>> out(n, {0.0, 0.0, 0.0, 1.0});
  auto quaternion = [](Vec3 d) -> std::array<double, 4> {
    const double yaw = std::atan2(d.y, d.x);
    const double pitch = -std::atan2(d.z, std::hypot(d.x, d.y));
    const double sz = std::sin(yaw / 2), cz = std::cos(yaw / 2);
    const double sy = std::sin(pitch / 2), cy = std::cos(pitch / 2);
    return {-sz * sy, cz * sy, cy * sz, cz * cy};  // q_z(yaw) * q_y(pitch)
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (k < dirs.size() && dirs[k]) current = dirs[k];
    if (current) out[k] = quaternion(*current);
  }
  return out;
}

template <int D>
double z_of(const Vec<D>& p) {
  if constexpr (D == 3) {
    return p.z;
  } else {
    return 0.0;
  }
}

template <int D>
std::string path_document(std::span<const Vec<D>> points, const std::string& frame_id, int indent) {
  const auto q = orientations(points);
  OrderedJson poses = OrderedJson::array();
  for (std::size_t k = 0; k < points.size(); ++k) {
    poses.push_back({
        {"header", {{"frame_id", frame_id}}},
        {"pose",
         {{"position", {{"x", points[k].x}, {"y", points[k].y}, {"z", z_of<D>(points[k])}}},
          {"orientation", {{"x", q[k][0]}, {"y", q[k][1]}, {"z", q[k][2]}, {"w", q[k][3]}}}}},
    });
  }
  const OrderedJson doc = {
      {"schema", "ghpf.path/1"},
      {"header", {{"frame_id", frame_id}}},
      {"poses", std::move(poses)},
  };
  return doc.dump(indent);
}

template <int D>
std::string path_csv(std::span<const Vec<D>> points) {
  std::string text = D == 2 ? "x,y\n" : "x,y,z\n";
  for (const Vec<D>& p : points) {
    for (int axis = 0; axis < D; ++axis) {
      if (axis > 0) text += ',';
      text += shortest(p[axis]);
    }
    text += '\n';
  }
  return text;
}

template <int D>
void write_by_extension(const std::filesystem::path& path, std::span<const Vec<D>> points,
                        const std::string& frame_id) {
  const std::string ext = lower_extension(path);
  if (ext == ".json") return write_file_atomically(path, path_document(points, frame_id, 2) + "\n");
  if (ext == ".csv") return write_file_atomically(path, path_csv(points));
  detail::fail(
      ErrorCode::kUsage, path,
      "cannot tell the path format from the extension '" + ext + "' (expected .json or .csv)");
}

}  // namespace

std::string path_json(std::span<const Vec2> points, const std::string& frame_id, int indent) {
  return path_document(points, frame_id, indent);
}

std::string path_json(std::span<const Vec3> points, const std::string& frame_id, int indent) {
  return path_document(points, frame_id, indent);
}

void write_path_json(const std::filesystem::path& path, std::span<const Vec2> points,
                     const std::string& frame_id) {
  write_file_atomically(path, path_document(points, frame_id, 2) + "\n");
}

void write_path_json(const std::filesystem::path& path, std::span<const Vec3> points,
                     const std::string& frame_id) {
  write_file_atomically(path, path_document(points, frame_id, 2) + "\n");
}

void write_path_csv(const std::filesystem::path& path, std::span<const Vec2> points) {
  write_file_atomically(path, path_csv(points));
}

void write_path_csv(const std::filesystem::path& path, std::span<const Vec3> points) {
  write_file_atomically(path, path_csv(points));
}

void write_path(const std::filesystem::path& path, std::span<const Vec2> points,
                const std::string& frame_id) {
  write_by_extension(path, points, frame_id);
}

void write_path(const std::filesystem::path& path, std::span<const Vec3> points,
                const std::string& frame_id) {
  write_by_extension(path, points, frame_id);
}

}  // namespace ghpf::io
