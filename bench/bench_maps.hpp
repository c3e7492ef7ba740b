// SPDX-License-Identifier: Apache-2.0
// The benchmark maps: generated kinds (seeded, so every run solves the same problem) and the
// shipped and shared real maps.
#pragma once

#include <string>

#include "ghpf/grid/grid.hpp"

namespace ghpf::bench {

enum class MapKind { kUniform, kWhiteNoise, kObstacles, kObstaclesFloor };

/// An n x n map of the kind, with the cells at (n/8, n/8) and (n - n/8 - 1, n - n/8 - 1) (the
/// start and goal used by the benchmarks) set to P = 1.
FitnessMap generated_map(MapKind kind, int n);
const char* kind_name(MapKind kind);
CellIndex bench_start(int n);
CellIndex bench_goal(int n);

}  // namespace ghpf::bench
