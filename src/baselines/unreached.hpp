// SPDX-License-Identifier: Apache-2.0
// The cost of a cell that a graph search has not reached: one definition for every baseline.
#pragma once

#include <limits>

namespace ghpf::baselines {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace ghpf::baselines
