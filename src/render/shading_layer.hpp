// SPDX-License-Identifier: Apache-2.0
// The base of the picture: P as grey, optionally tinted by V.
#pragma once

#include "canvas.hpp"
#include "map_samples.hpp"

namespace ghpf::render::detail {

/// Paints every pixel: grey = P (1 white, 0 black), blended towards the colour of V in
/// proportion to the admissible fraction when `tint` is set. Pixels over forbidden or excluded
/// cells keep their plain grey, so P = 0 walls stay black.
void draw_shading(Canvas& canvas, const MapSamples& samples, bool tint);

}  // namespace ghpf::render::detail
