// SPDX-License-Identifier: Apache-2.0
// Canonical map and volume generators shared by the core tests (one problem generator, many
// solvers), written once for both dimensions with the named 2D and 3D forms the tests call; the
// typed-test list, cubes, corners and points come from dimensions.hpp.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <type_traits>

#include "dimensions.hpp"
#include "ghpf/grid/grid.hpp"

namespace ghpf::testing {

/// A problem of eq. (10): P with V = 1 at `start` and 0 at `goal`, named for messages.
template <int D>
struct Case {
  const char* name;
  Fitness<D> p;
  Index<D> start, goal;
};

/// Random obstacle cells (P = `blocked`) with probability `fraction`; elsewhere graded P in
/// [lo, 1] (lo + (1 - lo) U), or 1 when not graded (which draws no second number).
template <int D>
Fitness<D> obstacle_grid(const Geometry<D>& g, std::uint32_t seed, double fraction,
                         double blocked = 0.0, bool graded = true, double lo = 0.05) {
  Fitness<D> p(g, 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    const double r = u(rng);
    v = r < fraction ? blocked : (graded ? lo + (1.0 - lo) * u(rng) : 1.0);
  }
  return p;
}

inline FitnessMap uniform_map(int nx, int ny, double value = 1.0, double resolution = 1.0) {
  return FitnessMap(GridGeometry{nx, ny, resolution, {0.0, 0.0}}, value);
}

inline FitnessVolume uniform_volume(int nx, int ny, int nz, double value = 1.0,
                                    double resolution = 1.0) {
  return FitnessVolume(VolumeGeometry{nx, ny, nz, resolution, {0.0, 0.0, 0.0}}, value);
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
  return obstacle_grid(uniform_map(nx, ny).geometry(), seed, fraction, blocked, graded);
}

/// Random blocked voxels (P = 0) with probability `fraction`, graded P in [0.05, 1] elsewhere
/// (or 1 when not graded).
inline FitnessVolume obstacle_volume(int nx, int ny, int nz, std::uint32_t seed, double fraction,
                                     bool graded = true) {
  return obstacle_grid(uniform_volume(nx, ny, nz).geometry(), seed, fraction, 0.0, graded);
}

}  // namespace ghpf::testing
