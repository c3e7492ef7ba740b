// SPDX-License-Identifier: Apache-2.0
// Internal: the PGM and PNG codecs behind read_image / write_png / write_gray.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "ghpf/io/image.hpp"

namespace ghpf::io::detail {

bool looks_like_png(std::string_view bytes);
bool looks_like_pgm(std::string_view bytes);

/// Decoders: `file` only names the source in error messages.
Image decode_pgm(std::string_view bytes, const std::filesystem::path& file);
Image decode_png(std::string_view bytes, const std::filesystem::path& file);

/// Binary PGM (P5, maxval 255) of 8-bit grey samples, row 0 the top.
std::string encode_pgm(int width, int height, const std::uint8_t* gray);

/// 8-bit PNG, `channels` 1 (grey) or 3 (RGB), row 0 the top.
std::string encode_png(int width, int height, int channels, const std::uint8_t* samples,
                       const std::filesystem::path& file);

}  // namespace ghpf::io::detail
