// SPDX-License-Identifier: Apache-2.0
#include "bench_maps.hpp"

#include <random>

namespace ghpf::bench {

CellIndex bench_start(int n) {
  return {n / 8, n / 8};
}
CellIndex bench_goal(int n) {
  return {n - n / 8 - 1, n - n / 8 - 1};
}

const char* kind_name(MapKind kind) {
  switch (kind) {
    case MapKind::kUniform:
      return "uniform";
    case MapKind::kWhiteNoise:
      return "noise";
    case MapKind::kObstacles:
      return "obstacles30";
    case MapKind::kObstaclesFloor:
      return "obstacles30_floor1e-6";
  }
  return "?";
}

FitnessMap generated_map(MapKind kind, int n) {
  FitnessMap p(GridGeometry{n, n, 1.0, {0.0, 0.0}}, 1.0);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    switch (kind) {
      case MapKind::kUniform:
        break;
      case MapKind::kWhiteNoise:
        v = 0.01 + 0.99 * u(rng);
        break;  // the paper's Fig. 17
      case MapKind::kObstacles:
        v = u(rng) < 0.3 ? 0.0 : 1.0;
        break;
      case MapKind::kObstaclesFloor:
        v = u(rng) < 0.3 ? 1e-6 : 1.0;
        break;
    }
  }
  p[bench_start(n)] = 1.0;
  p[bench_goal(n)] = 1.0;
  return p;
}

}  // namespace ghpf::bench
