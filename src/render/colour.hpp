// SPDX-License-Identifier: Apache-2.0
// Colours as floats in [0, 1] (sRGB, not linearised: the picture is for eyes, not photometry).
#pragma once

namespace ghpf::render::detail {

struct Rgb {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
};

inline Rgb lerp(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

inline Rgb scaled(Rgb a, float s) {
  return {a.r * s, a.g * s, a.b * s};
}

/// An 8-bit colour literal, for palettes written the way designers publish them.
constexpr Rgb rgb8(int r, int g, int b) {
  return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f,
          static_cast<float>(b) / 255.0f};
}

}  // namespace ghpf::render::detail
