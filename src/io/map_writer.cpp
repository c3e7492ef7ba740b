// SPDX-License-Identifier: Apache-2.0
// P maps out as .npy (+ sidecar), nav2 YAML + PGM, or a plain grey image.
#include "ghpf/io/map_writer.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "ghpf/grid/validate.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

enum class MapFileKind { kNpy, kYaml, kImage };

std::string lower_ext(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

MapFileKind kind_of(const fs::path& path) {
  const std::string ext = lower_ext(path);
  if (ext == ".npy") return MapFileKind::kNpy;
  if (ext == ".yaml" || ext == ".yml") return MapFileKind::kYaml;
  if (ext == ".pgm" || ext == ".png") return MapFileKind::kImage;
  detail::fail(ErrorCode::kUsage, path,
               "cannot tell the map format from the extension '" + ext +
                   "' (expected .npy, .yaml, .yml, .pgm or .png)");
}

fs::path yaml_image(const fs::path& yaml) {
  fs::path image = yaml;
  image.replace_extension(".pgm");
  return image;
}

// Image rows run north to south; P rows south to north. For a nav2 map P is first rounded to
// the 0.01 steps of its occupancy, so the two roundings (to 1/255, then to 1/100 when nav2
// reads it) cannot add up to more than half a step.
std::vector<std::uint8_t> grey_north_up(const FitnessMap& p, bool hundredths) {
  std::vector<std::uint8_t> grey(p.size());
  std::size_t out = 0;
  for (int j = p.ny() - 1; j >= 0; --j) {
    for (int i = 0; i < p.nx(); ++i) {
      const double v = hundredths ? std::nearbyint(100.0 * p(i, j)) / 100.0 : p(i, j);
      grey[out++] = static_cast<std::uint8_t>(std::nearbyint(255.0 * v));
    }
  }
  return grey;
}

// Shortest text that reads back to the same double.
std::string shortest(double v) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), ec == std::errc{} ? end : buf.data());
}

std::string nav2_yaml(const fs::path& image, const GridGeometry& g,
                      const std::vector<std::string>& comment) {
  std::string text;
  for (const std::string& line : comment) text += "# " + line + "\n";
  text += "image: " + image.filename().string() + "\n";
  text += "mode: scale\n";
  text += "resolution: " + shortest(g.resolution) + "\n";
  text += "origin: [" + shortest(g.origin.x) + ", " + shortest(g.origin.y) + ", 0.0]\n";
  text += "negate: 0\n";
  text += "occupied_thresh: 1.0\n";
  text += "free_thresh: 0.0\n";
  return text;
}

}  // namespace

std::vector<fs::path> map_output_files(const fs::path& path) {
  switch (kind_of(path)) {
    case MapFileKind::kNpy:
      return {path, sidecar_path(path)};
    case MapFileKind::kYaml:
      return {path, yaml_image(path)};
    case MapFileKind::kImage:
      return {path};
  }
  return {path};
}

void write_fitness_map(const fs::path& path, const FitnessMap& p,
                       const std::vector<std::string>& comment) {
  const MapFileKind kind = kind_of(path);
  validate_fitness(p, path.string());
  const GridGeometry& g = p.geometry();
  switch (kind) {
    case MapFileKind::kNpy: {
      const std::vector<std::size_t> shape{static_cast<std::size_t>(g.ny),
                                           static_cast<std::size_t>(g.nx)};
      write_npy(path, p.storage(), shape);
      write_grid_sidecar(path, g, shape, "fitness P", "1");
      break;
    }
    case MapFileKind::kYaml: {
      const fs::path image = yaml_image(path);
      write_gray(image, g.nx, g.ny, grey_north_up(p, true));
      write_file_atomically(path, nav2_yaml(image, g, comment));
      break;
    }
    case MapFileKind::kImage:
      write_gray(path, g.nx, g.ny, grey_north_up(p, false));
      break;
  }
}

}  // namespace ghpf::io
