// SPDX-License-Identifier: Apache-2.0
// Volume generators and solver-independent checks for the 3D tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "field_checks.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::testing {

inline FitnessVolume uniform_volume(int nx, int ny, int nz, double value = 1.0,
                                    double resolution = 1.0) {
  return FitnessVolume(VolumeGeometry{nx, ny, nz, resolution, {0.0, 0.0, 0.0}}, value);
}

/// Random blocked voxels (P = 0) with probability `fraction`, graded P in [0.05, 1] elsewhere
/// (or 1 when not graded).
inline FitnessVolume obstacle_volume(int nx, int ny, int nz, std::uint32_t seed, double fraction,
                                     bool graded = true) {
  FitnessVolume p = uniform_volume(nx, ny, nz);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    const double r = u(rng);
    v = r < fraction ? 0.0 : (graded ? 0.05 + 0.95 * u(rng) : 1.0);
  }
  return p;
}

/// The 7-point flux imbalance over active voxels over the current injected beside the source:
/// the relative residual of eq. (10), recomputed from P and V alone (not the solver's operator).
inline double independent_relative_residual(const FitnessVolume& p, const VolumePotential& pot) {
  const VolumeGeometry& g = p.geometry();
  const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  double r2 = 0.0;
  double b2 = 0.0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        if (pot.state(i, j, k) != CellState::kActive) continue;
        double imbalance = 0.0;
        double injected = 0.0;
        for (const auto& s : d) {
          const VoxelIndex n{i + s[0], j + s[1], k + s[2]};
          if (!g.contains(n)) continue;  // zero flux through the boundary
          const double cond = hm(p(i, j, k), p[n]);
          imbalance += cond * (pot.v[n] - pot.v(i, j, k));
          if (pot.state[n] == CellState::kSource) injected += cond;
        }
        r2 += imbalance * imbalance;
        b2 += injected * injected;
      }
    }
  }
  return std::sqrt(r2) / std::sqrt(b2);
}

/// How far an active voxel's V lies outside [min, max] of its admissible face neighbours.
inline double max_principle_violation(const VolumePotential& pot) {
  const VolumeGeometry& g = pot.v.geometry();
  const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  double worst = 0.0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        if (pot.state(i, j, k) != CellState::kActive) continue;
        double lo = 2.0;
        double hi = -1.0;
        for (const auto& s : d) {
          const VoxelIndex n{i + s[0], j + s[1], k + s[2]};
          if (!g.contains(n) || !is_admissible(pot.state[n])) continue;
          lo = std::min(lo, pot.v[n]);
          hi = std::max(hi, pot.v[n]);
        }
        worst = std::max({worst, lo - pot.v(i, j, k), pot.v(i, j, k) - hi});
      }
    }
  }
  return worst;
}

}  // namespace ghpf::testing
