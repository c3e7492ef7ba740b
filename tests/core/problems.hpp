// SPDX-License-Identifier: Apache-2.0
// Canonical map generators shared by the core tests (one problem generator, many solvers).
#pragma once

#include <cstdint>
#include <random>

#include "ghpf/grid/grid.hpp"

namespace ghpf::testing {

inline FitnessMap uniform_map(int nx, int ny, double value = 1.0, double resolution = 1.0) {
  return FitnessMap(GridGeometry{nx, ny, resolution, {0.0, 0.0}}, value);
}

/// P = lo + (1 - lo) U, the paper's white-noise environment (Fig. 17).
inline FitnessMap white_noise_map(int nx, int ny, std::uint32_t seed, double lo = 0.01) {
  FitnessMap p = uniform_map(nx, ny);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) v = lo + (1.0 - lo) * u(rng);
  return p;
}

/// Random obstacle cells (P = blocked) with probability `fraction`, graded P elsewhere.
inline FitnessMap obstacle_map(int nx, int ny, std::uint32_t seed, double fraction,
                               double blocked = 0.0, bool graded = true) {
  FitnessMap p = uniform_map(nx, ny);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    const double r = u(rng);
    v = r < fraction ? blocked : (graded ? 0.05 + 0.95 * u(rng) : 1.0);
  }
  return p;
}

}  // namespace ghpf::testing
