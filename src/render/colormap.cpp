// SPDX-License-Identifier: Apache-2.0
#include "colormap.hpp"

#include <array>
#include <cmath>

namespace ghpf::render::detail {

namespace {

// Eleven evenly spaced stops of the published viridis scale (van der Walt and Smith, 2015).
// Piecewise-linear interpolation between them stays within a few 8-bit levels of the full
// 256-entry table, which is far below what a contour picture can show.
constexpr std::array<Rgb, 11> kViridisStops = {
    rgb8(0x44, 0x01, 0x54), rgb8(0x48, 0x24, 0x75), rgb8(0x41, 0x44, 0x87), rgb8(0x35, 0x5f, 0x8d),
    rgb8(0x2a, 0x78, 0x8e), rgb8(0x21, 0x91, 0x8c), rgb8(0x22, 0xa8, 0x84), rgb8(0x44, 0xbf, 0x70),
    rgb8(0x7a, 0xd1, 0x51), rgb8(0xbd, 0xdf, 0x26), rgb8(0xfd, 0xe7, 0x25),
};

}  // namespace

Rgb viridis(double t) {
  if (!(t > 0.0)) return kViridisStops.front();  // also catches NaN
  if (t >= 1.0) return kViridisStops.back();
  const double x = t * static_cast<double>(kViridisStops.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(x));
  return lerp(kViridisStops[k], kViridisStops[k + 1],
              static_cast<float>(x - static_cast<double>(k)));
}

}  // namespace ghpf::render::detail
