// SPDX-License-Identifier: Apache-2.0
// Checks of user data before planning.
#pragma once

#include <string_view>

#include "ghpf/grid.hpp"

namespace ghpf {

/// Throws Error(kInvalidMap) naming the first cell whose P is NaN, infinite, negative or > 1.
/// `source` names the map in the message.
void validate_fitness(const FitnessMap& p, std::string_view source = "map");

}  // namespace ghpf
