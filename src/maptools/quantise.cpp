// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/quantise.hpp"

#include "ghpf/error.hpp"

namespace ghpf::maptools {

Layer binary_quantise(const Layer& layer, double threshold) {
  if (!(threshold > 0.0 && threshold <= 1.0)) {
    throw Error(ErrorCode::kUsage, "quantise: --threshold must lie in (0, 1]");
  }
  Layer out = layer;
  for (double& p : out.storage()) {
    if (!is_unknown(p)) p = p >= threshold ? 1.0 : 0.0;
  }
  return out;
}

}  // namespace ghpf::maptools
