// SPDX-License-Identifier: Apache-2.0
// Combining layers of independent evidence.
#pragma once

#include <span>
#include <string>

#include "ghpf/maptools/layer.hpp"

namespace ghpf::maptools {

/// The cell-wise product of the layers: if each layer is the probability that a cell is fit
/// with respect to one independent cause (terrain, threats, sensing), the product is the
/// probability that it is fit with respect to all of them. A cell unknown in any layer is
/// unknown in the product. The layers must share one grid (require_same_grid, Error(kUsage)
/// naming `names[k]`); at least one layer.
Layer product(std::span<const Layer> layers, std::span<const std::string> names);

}  // namespace ghpf::maptools
