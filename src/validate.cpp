// SPDX-License-Identifier: Apache-2.0
#include "ghpf/validate.hpp"

#include <cmath>
#include <sstream>

#include "ghpf/error.hpp"

namespace ghpf {

void validate_fitness(const FitnessMap& p, std::string_view source) {
  const GridGeometry& g = p.geometry();
  if (p.size() != g.cell_count() || g.nx <= 0 || g.ny <= 0) {
    throw Error(ErrorCode::kFormat, std::string(source) + ": empty map or size mismatch");
  }
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution)) {
    throw Error(ErrorCode::kInvalidMap,
                std::string(source) + ": resolution must be a positive number");
  }
  if (!std::isfinite(g.origin.x) || !std::isfinite(g.origin.y)) {
    throw Error(ErrorCode::kInvalidMap, std::string(source) + ": origin must be finite");
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double v = p.storage()[k];
    const char* problem = nullptr;
    if (std::isnan(v))
      problem = "is NaN";
    else if (std::isinf(v))
      problem = "is infinite";
    else if (v < 0.0)
      problem = "is negative";
    else if (v > 1.0)
      problem = "is greater than 1";
    if (problem != nullptr) {
      const CellIndex c = g.cell_of_index(k);
      std::ostringstream msg;
      msg << source << ": P at cell (" << c.i << ", " << c.j << ") " << problem << " (" << v
          << "); P must lie in [0, 1]";
      throw Error(ErrorCode::kInvalidMap, msg.str());
    }
  }
}

}  // namespace ghpf
