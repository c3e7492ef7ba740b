// SPDX-License-Identifier: Apache-2.0
// Pixels to nav_msgs/OccupancyGrid values exactly as nav2's loadMapFromFile (map_io.cpp, the
// Eigen version of 2025) computes them, and occupancy to fitness.
//
// nav2 asks GraphicsMagick (16-bit quantum) for an 8-bit grey "intensity" of each pixel, then
//   trinary/scale: x = grey / 255 (float), occ = negate ? x : 1 - x,
//                  100 if occ >= occupied_thresh, then 0 if occ <= free_thresh, else -1;
//                  scale: free < occ < occupied -> round((occ - free) / (occupied - free) * 100);
//                  a pixel with alpha < 255 (when the image has alpha) -> -1 in both modes;
//   raw:           the grey value itself if 0..100, else -1 (no negate, no alpha);
// and flips the rows so that row 0 is the bottom of the image.
#include <cmath>
#include <cstdint>

#include "ghpf/io/image.hpp"
#include "ghpf/io/nav2_map.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

constexpr std::int8_t kFree = 0;
constexpr std::int8_t kOccupied = 100;
constexpr std::int8_t kUnknown = -1;

// A sample on GraphicsMagick's 16-bit quantum scale (0..65535).
std::uint32_t to_quantum(std::uint32_t sample, std::uint32_t max_value) {
  if (max_value == 65535) return sample;
  if (max_value == 255) return sample * 257u;
  return (sample * 65535u + max_value / 2) / max_value;
}

// GraphicsMagick's grey conversion (SetImageType(GrayscaleType) -> RGBTransformImage to
// GRAYColorspace): Rec. 601 luma from single-precision tables, 0.299f R + 0.587f G + 0.114f B
// summed in float on the 16-bit scale, rounded there (+0.5, floor), then cut, not rounded, to 8
// bits by the 8-bit "I" export (ScaleQuantumToChar, q / 257). Grey images skip the transform.
std::uint8_t magick_gray8(const Image& image, std::size_t pixel) {
  const std::size_t base = pixel * static_cast<std::size_t>(image.channels);
  const std::uint32_t r = to_quantum(image.samples[base], image.max_value);
  std::uint32_t gray = r;
  if (image.channels >= 3) {
    const std::uint32_t g = to_quantum(image.samples[base + 1], image.max_value);
    const std::uint32_t b = to_quantum(image.samples[base + 2], image.max_value);
    const float luma = 0.299f * static_cast<float>(r) + 0.587f * static_cast<float>(g) +
                       0.114f * static_cast<float>(b);
    const double v = static_cast<double>(luma);
    gray = v > 65535.0 ? 65535u : static_cast<std::uint32_t>(std::floor(v + 0.5));
  }
  return static_cast<std::uint8_t>(gray / 257u);
}

std::uint8_t magick_alpha8(const Image& image, std::size_t pixel) {
  if (image.channels != 2 && image.channels != 4) return 255;
  const std::size_t index = pixel * static_cast<std::size_t>(image.channels) +
                            static_cast<std::size_t>(image.channels - 1);
  return static_cast<std::uint8_t>(to_quantum(image.samples[index], image.max_value) / 257u);
}

// Thresholds are compared in single precision, as nav2's Eigen float matrices do.
struct Thresholds {
  float occupied;
  float free;
  float span;  // occupied - free, computed in double then stored as float, as in nav2
};

std::int8_t thresholded(std::uint8_t gray, bool negate, Nav2Mode mode, const Thresholds& t) {
  float occ = static_cast<float>(gray) / 255.0f;
  if (!negate) occ = 1.0f - occ;
  std::int8_t cell = kUnknown;
  if (occ >= t.occupied) cell = kOccupied;
  if (occ <= t.free) cell = kFree;  // applied second, so it wins if the thresholds overlap
  if (mode == Nav2Mode::kScale && occ > t.free && occ < t.occupied) {
    cell = static_cast<std::int8_t>(std::round((occ - t.free) / t.span * 100.0f));
  }
  return cell;
}

void check_image(const Image& image, const std::filesystem::path& file) {
  const std::size_t expected = static_cast<std::size_t>(image.width) *
                               static_cast<std::size_t>(image.height) *
                               static_cast<std::size_t>(image.channels);
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.samples.size() != expected || image.max_value == 0 || image.max_value > 65535) {
    detail::fail(ErrorCode::kInternal, file, "decoded image is inconsistent");
  }
}

}  // namespace

Field<std::int8_t> load_nav2_occupancy(const Nav2MapInfo& info) {
  const Image image = read_image(info.image);
  check_image(image, info.image);
  GridGeometry geometry;
  geometry.nx = image.width;
  geometry.ny = image.height;
  geometry.resolution = info.resolution;
  geometry.origin = info.origin;
  Field<std::int8_t> grid(geometry, kUnknown);

  const Thresholds t{static_cast<float>(info.occupied_thresh), static_cast<float>(info.free_thresh),
                     static_cast<float>(info.occupied_thresh - info.free_thresh)};
  const bool has_alpha = image.channels == 2 || image.channels == 4;
  for (int row = 0; row < image.height; ++row) {
    const int j = image.height - 1 - row;  // image row 0 is the top, grid row 0 the bottom
    for (int i = 0; i < image.width; ++i) {
      const std::size_t pixel =
          static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
          static_cast<std::size_t>(i);
      const std::uint8_t gray = magick_gray8(image, pixel);
      std::int8_t cell = kUnknown;
      if (info.mode == Nav2Mode::kRaw) {
        cell = gray <= kOccupied ? static_cast<std::int8_t>(gray) : kUnknown;
      } else {
        cell = thresholded(gray, info.negate, info.mode, t);
        if (has_alpha && magick_alpha8(image, pixel) < 255) cell = kUnknown;
      }
      grid(i, j) = cell;
    }
  }
  return grid;
}

FitnessMap occupancy_to_fitness(const Field<std::int8_t>& occupancy, double unknown_fitness) {
  FitnessMap p(occupancy.geometry(), 0.0);
  const auto& occ = occupancy.storage();
  auto& out = p.storage();
  for (std::size_t k = 0; k < occ.size(); ++k) {
    // Values outside 0..100 mean "unknown" in nav_msgs/OccupancyGrid, like -1.
    const int v = occ[k];
    out[k] = (v >= 0 && v <= 100) ? 1.0 - v / 100.0 : unknown_fitness;
  }
  return p;
}

}  // namespace ghpf::io
