// SPDX-License-Identifier: Apache-2.0
// Small maps for the HPF settings' tests: a rectangle with obstacles (the scene of Fig. 7).
#pragma once

#include <cstdint>

#include "problems.hpp"

namespace ghpf::testing {

/// nx x ny, P = 1 with two rectangular P = 0 obstacles and, with a seed, random P = 0 cells
/// (fraction 0.06) and graded P elsewhere. The goal cell (nx - 3, ny / 2) is kept free.
inline FitnessMap fig7_map(int nx, int ny, std::uint32_t seed = 0) {
  FitnessMap p = seed == 0 ? uniform_map(nx, ny) : obstacle_map(nx, ny, seed, 0.06);
  for (int j = ny / 4; j < ny / 2 + 2; ++j) p(nx / 3, j) = 0.0;
  for (int i = nx / 2; i < nx / 2 + 3; ++i)
    for (int j = 2 * ny / 3; j < 2 * ny / 3 + 2; ++j) p(i, j) = 0.0;
  p(nx - 3, ny / 2) = 1.0;
  return p;
}

inline CellIndex fig7_goal(const FitnessMap& p) {
  return {p.nx() - 3, p.ny() / 2};
}

}  // namespace ghpf::testing
