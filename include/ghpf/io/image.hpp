// SPDX-License-Identifier: Apache-2.0
// Greyscale/colour raster images: PGM (P2, P5; 8 and 16 bit) and PNG (through libpng).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/render/rgb_image.hpp"

namespace ghpf::io {

/// A decoded image, row 0 the TOP row (as stored in the file). Samples are in [0, max_value].
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;                    ///< 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  std::uint32_t max_value = 255;       ///< 255 or 65535 (PGM may give any maxval up to 65535)
  std::vector<std::uint16_t> samples;  ///< width*height*channels, interleaved
};

/// Reads a PGM or PNG by content (magic bytes), refusing absurd sizes before allocating
/// (check_grid_size). Error(kIo) if unreadable, Error(kFormat) if malformed, naming the file.
Image read_image(const std::filesystem::path& path);

/// Writes the renderer's RGB picture as a PNG atomically (write_file_atomically).
void write_png(const std::filesystem::path& path, const render::RgbImage& image);

/// Writes an 8-bit greyscale PNG or PGM (chosen by extension), row 0 the top row, atomically.
void write_gray(const std::filesystem::path& path, int width, int height,
                const std::vector<std::uint8_t>& gray);

/// An image used directly as P: brightness / max_value (colour averaged over R, G, B; alpha
/// ignored). Rows are flipped so that row 0 of the field is the SOUTH edge.
FitnessMap image_to_fitness(const Image& image, double resolution, Vec2 origin);

}  // namespace ghpf::io
