// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/combine.hpp"

#include "ghpf/error.hpp"

namespace ghpf::maptools {

Layer product(std::span<const Layer> layers, std::span<const std::string> names) {
  if (layers.empty()) throw Error(ErrorCode::kUsage, "combine: no layers");
  if (names.size() != layers.size()) {
    throw Error(ErrorCode::kInternal, "combine: one name per layer expected");
  }
  Layer out = layers[0];
  for (std::size_t l = 1; l < layers.size(); ++l) {
    require_same_grid(out.geometry(), names[0], layers[l].geometry(), names[l]);
    // NaN (unknown) times anything is NaN: unknown in any layer stays unknown.
    for (std::size_t k = 0; k < out.size(); ++k) out.storage()[k] *= layers[l].storage()[k];
  }
  return out;
}

}  // namespace ghpf::maptools
