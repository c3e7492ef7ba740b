// SPDX-License-Identifier: Apache-2.0
#include "ghpf/grid/validate.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "ghpf/error.hpp"

namespace ghpf {

template <int D>
void validate_fitness(const Fitness<D>& p, std::string_view source) {
  const Geometry<D>& g = p.geometry();
  bool empty = p.size() != g.cell_count();
  for (int axis = 0; axis < D; ++axis) empty = empty || g.extent(axis) <= 0;
  if (empty) {
    throw Error(ErrorCode::kFormat,
                std::string(source) + ": empty " + kGridWord<D> + " or size mismatch");
  }
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution)) {
    throw Error(ErrorCode::kInvalidMap,
                std::string(source) + ": resolution must be a positive number");
  }
  for (int axis = 0; axis < D; ++axis) {
    if (!std::isfinite(g.origin[axis])) {
      throw Error(ErrorCode::kInvalidMap, std::string(source) + ": origin must be finite");
    }
  }
  const std::vector<double>& values = p.storage();
  for (std::size_t n = 0; n < values.size(); ++n) {
    const double v = values[n];
    const char* problem = fitness_value_problem(v);
    if (problem == nullptr) continue;
    std::ostringstream msg;
    msg << source << ": P at " << kCellWord<D> << " " << index_text(g.cell_of_index(n)) << " "
        << problem << " (" << v << "); P must lie in [0, 1]";
    throw Error(ErrorCode::kInvalidMap, msg.str());
  }
}

const char* fitness_value_problem(double p) {
  if (p >= 0.0 && p <= 1.0) return nullptr;  // false for NaN
  return std::isnan(p)   ? "is NaN"
         : std::isinf(p) ? "is infinite"
         : p < 0.0       ? "is negative"
                         : "is greater than 1";
}

template void validate_fitness<2>(const Fitness<2>&, std::string_view);
template void validate_fitness<3>(const Fitness<3>&, std::string_view);

}  // namespace ghpf
