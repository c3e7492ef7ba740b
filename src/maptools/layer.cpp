// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/layer.hpp"

#include <sstream>
#include <string>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"

namespace ghpf::maptools {

FitnessMap fill_unknown(const Layer& layer, double unknown_fitness, std::string_view source) {
  if (!(unknown_fitness >= 0.0 && unknown_fitness <= 1.0)) {
    throw Error(ErrorCode::kUsage, "the P of unknown cells must lie in [0, 1]");
  }
  FitnessMap p = layer;
  for (double& v : p.storage()) {
    if (is_unknown(v)) v = unknown_fitness;
  }
  validate_fitness(p, source);
  return p;
}

void require_same_grid(const GridGeometry& a, std::string_view a_name, const GridGeometry& b,
                       std::string_view b_name) {
  if (a.nx == b.nx && a.ny == b.ny && a.resolution == b.resolution && a.origin == b.origin) return;
  const auto describe = [](const GridGeometry& g) {
    std::ostringstream s;
    s << g.nx << " x " << g.ny << " cells of " << g.resolution << " m at (" << g.origin.x << ", "
      << g.origin.y << ")";
    return s.str();
  };
  throw Error(ErrorCode::kUsage, std::string(a_name) + " (" + describe(a) + ") and " +
                                     std::string(b_name) + " (" + describe(b) +
                                     ") are not on the same grid");
}

}  // namespace ghpf::maptools
