// SPDX-License-Identifier: Apache-2.0
#include "bench_maps.hpp"

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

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

namespace {

// Whether the goal is reachable from the start through P > 0 (4-connected).
bool connected(const FitnessMap& p, CellIndex from, CellIndex to) {
  const GridGeometry& g = p.geometry();
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::deque<CellIndex> queue{from};
  seen[g.index(from)] = 1;
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    if (c == to) return true;
    for (const CellIndex d : {CellIndex{c.i + 1, c.j}, CellIndex{c.i - 1, c.j},
                              CellIndex{c.i, c.j + 1}, CellIndex{c.i, c.j - 1}}) {
      if (g.contains(d) && p[d] > 0.0 && !seen[g.index(d)]) {
        seen[g.index(d)] = 1;
        queue.push_back(d);
      }
    }
  }
  return false;
}

FitnessMap draw(MapKind kind, int n, std::uint32_t seed) {
  FitnessMap p(GridGeometry{n, n, 1.0, {0.0, 0.0}}, 1.0);
  std::mt19937 rng(seed);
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

}  // namespace

FitnessMap generated_map(MapKind kind, int n) {
  // 30 % random obstacles can seal the start or goal in: take the first seed that connects them
  // (with exact zeros; the floor variant uses the same cells).
  for (std::uint32_t seed = 12345;; ++seed) {
    FitnessMap p = draw(kind, n, seed);
    if (kind != MapKind::kObstacles && kind != MapKind::kObstaclesFloor) return p;
    if (connected(draw(MapKind::kObstacles, n, seed), bench_start(n), bench_goal(n))) return p;
  }
}

}  // namespace ghpf::bench
