// SPDX-License-Identifier: Apache-2.0
// Checks of user data before planning.
#pragma once

#include <string_view>

#include "ghpf/grid/grid.hpp"

namespace ghpf {

/// Throws Error(kInvalidMap) naming the first cell (voxel) whose P is NaN, infinite, negative or
/// > 1, and for a non-positive resolution or a non-finite origin; Error(kFormat) for an empty
/// grid or one whose values do not match its size. `source` names the map in the message.
template <int D>
void validate_fitness(const Fitness<D>& p, std::string_view source = "map");

extern template void validate_fitness<2>(const Fitness<2>&, std::string_view);
extern template void validate_fitness<3>(const Fitness<3>&, std::string_view);

/// What is wrong with a value of P, as validate_fitness's message says it ("is NaN", "is
/// infinite", "is negative", "is greater than 1"), or nullptr for a value in [0, 1].
const char* fitness_value_problem(double p);

}  // namespace ghpf
