// SPDX-License-Identifier: Apache-2.0
// White-noise maps: the "extreme disorder" environment of the paper (Sec. V.4, Fig. 17).
#pragma once

#include <cstdint>

#include "ghpf/grid/grid.hpp"

namespace ghpf::maptools {

/// Independent P per cell, uniform on (low, high) with 0 <= low < high <= 1 (else
/// Error(kUsage)). Reproducible everywhere: the uniforms come from the 53 top bits of
/// std::mt19937_64 seeded with `seed` (its output is fixed by the C++ standard, unlike
/// std::uniform_real_distribution's), one draw per cell in row-major order from the south row,
/// u = (bits + 1/2) / 2^53, never exactly 0 or 1.
FitnessMap white_noise(const GridGeometry& geometry, std::uint64_t seed, double low = 0.0,
                       double high = 1.0);

}  // namespace ghpf::maptools
