// SPDX-License-Identifier: Apache-2.0
// The colour scale for V.
#pragma once

#include "colour.hpp"

namespace ghpf::render::detail {

/// Viridis-like colour for t in [0, 1] (clamped; NaN gives the t = 0 colour): dark blue-violet
/// at 0 (the goal, V = 0), yellow at 1 (the start, V = 1). Perceptually ordered and readable
/// without colour vision, which matters because V is read as "distance to go".
Rgb viridis(double t);

}  // namespace ghpf::render::detail
