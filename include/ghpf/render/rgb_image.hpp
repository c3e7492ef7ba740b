// SPDX-License-Identifier: Apache-2.0
// The picture type the renderer draws into: 8-bit RGB, row 0 the top row.
#pragma once

#include <cstdint>
#include <vector>

namespace ghpf::render {

/// An 8-bit RGB picture, row 0 the TOP row (as image files store it). io::write_png writes it.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width*height*3
};

}  // namespace ghpf::render
