// SPDX-License-Identifier: Apache-2.0
// Image files in and out, and an image used directly as a fitness map.
#include "ghpf/io/image.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "file_extension.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/limits.hpp"
#include "image_codecs.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

using ghpf::io::detail::lower_extension;

void check_raster(const std::filesystem::path& path, int width, int height, std::size_t size,
                  int channels) {
  if (width <= 0 || height <= 0 ||
      size != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                  static_cast<std::size_t>(channels)) {
    detail::fail(ErrorCode::kInternal, path,
                 "image to write has " + std::to_string(size) + " samples, not " +
                     std::to_string(width) + " x " + std::to_string(height) + " x " +
                     std::to_string(channels));
  }
}

}  // namespace

Image read_image(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) detail::fail(ErrorCode::kFormat, path, "empty file, not an image");
  if (detail::looks_like_png(bytes)) return detail::decode_png(bytes, path);
  if (detail::looks_like_pgm(bytes)) return detail::decode_pgm(bytes, path);
  detail::fail(ErrorCode::kFormat, path, "not a PNG or PGM (P2/P5) image: unknown magic bytes");
}

void write_png(const std::filesystem::path& path, const render::RgbImage& image) {
  check_raster(path, image.width, image.height, image.rgb.size(), 3);
  write_file_atomically(path,
                        detail::encode_png(image.width, image.height, 3, image.rgb.data(), path));
}

void write_gray(const std::filesystem::path& path, int width, int height,
                const std::vector<std::uint8_t>& gray) {
  check_raster(path, width, height, gray.size(), 1);
  const std::string ext = lower_extension(path);
  if (ext == ".png") {
    write_file_atomically(path, detail::encode_png(width, height, 1, gray.data(), path));
  } else if (ext == ".pgm") {
    write_file_atomically(path, detail::encode_pgm(width, height, gray.data()));
  } else {
    detail::fail(
        ErrorCode::kUsage, path,
        "cannot tell the image format from the extension '" + ext + "' (expected .png or .pgm)");
  }
}

FitnessMap image_to_fitness(const Image& image, double resolution, Vec2 origin) {
  check_grid_size(image.width, image.height, "image");
  if (image.channels < 1 || image.channels > 4 || image.max_value == 0 ||
      image.samples.size() != static_cast<std::size_t>(image.width) *
                                  static_cast<std::size_t>(image.height) *
                                  static_cast<std::size_t>(image.channels)) {
    throw Error(ErrorCode::kInternal,
                "image_to_fitness: the image's samples do not match its size");
  }
  GridGeometry geometry;
  geometry.nx = image.width;
  geometry.ny = image.height;
  geometry.resolution = resolution;
  geometry.origin = origin;
  FitnessMap p(geometry, 0.0);
  const auto channels = static_cast<std::size_t>(image.channels);
  // Brightness is the plain mean of the colour channels (alpha ignored): a user-drawn fitness
  // image means what its grey levels say, with no perceptual weighting.
  const std::size_t colour = channels >= 3 ? 3 : 1;
  const double scale = 1.0 / (static_cast<double>(image.max_value) * static_cast<double>(colour));
  for (int row = 0; row < image.height; ++row) {
    const int j = image.height - 1 - row;  // image row 0 is the top, field row 0 the south edge
    for (int i = 0; i < image.width; ++i) {
      const std::size_t base =
          (static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
           static_cast<std::size_t>(i)) *
          channels;
      double sum = 0.0;
      for (std::size_t c = 0; c < colour; ++c) sum += image.samples[base + c];
      p(i, j) = sum * scale;
    }
  }
  return p;
}

}  // namespace ghpf::io
