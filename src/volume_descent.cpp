// SPDX-License-Identifier: Apache-2.0
#include "volume_descent.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "ghpf/error.hpp"

namespace ghpf::detail {

namespace {

bool admissible(const VolumePotential& p, VoxelIndex c) {
  return p.state.geometry().contains(c) && is_admissible(p.state[c]);
}

}  // namespace

bool move_is_clear(const VolumePotential& potential, VoxelIndex from, VoxelIndex to) {
  for (int k = std::min(from.k, to.k); k <= std::max(from.k, to.k); ++k) {
    for (int j = std::min(from.j, to.j); j <= std::max(from.j, to.j); ++j) {
      for (int i = std::min(from.i, to.i); i <= std::max(from.i, to.i); ++i) {
        if (!admissible(potential, {i, j, k})) return false;
      }
    }
  }
  return true;
}

std::vector<VoxelIndex> descent_path(const VolumePotential& potential, VoxelIndex from,
                                     double below, bool to_goal) {
  const VolumeGeometry& g = potential.state.geometry();
  const std::vector<double>& v = potential.v.storage();
  struct Node {
    double ridge;
    double length;
    std::size_t parent;
    bool done;
  };
  struct Entry {
    double ridge;
    double length;
    std::size_t voxel;
    bool operator>(const Entry& o) const {
      return ridge != o.ridge ? ridge > o.ridge : length > o.length;
    }
  };
  std::unordered_map<std::size_t, Node> nodes;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const std::size_t origin = g.index(from);
  const std::size_t goal = g.index(potential.goal);
  nodes[origin] = {v[origin], 0.0, origin, false};
  heap.push({v[origin], 0.0, origin});
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    Node& node = nodes[e.voxel];
    if (node.done) continue;
    node.done = true;
    const bool target = e.voxel == goal || (!to_goal && e.voxel != origin && v[e.voxel] < below);
    if (target) {
      std::vector<VoxelIndex> path;
      for (std::size_t c = e.voxel; c != origin; c = nodes[c].parent) {
        path.push_back(g.voxel_of_index(c));
      }
      std::reverse(path.begin(), path.end());
      return path;
    }
    const VoxelIndex c = g.voxel_of_index(e.voxel);
    for (int dk = -1; dk <= 1; ++dk) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (di == 0 && dj == 0 && dk == 0) continue;
          const VoxelIndex n{c.i + di, c.j + dj, c.k + dk};
          if (!admissible(potential, n) || !move_is_clear(potential, c, n)) continue;
          const std::size_t d = g.index(n);
          const double ridge = std::max(e.ridge, v[d]);
          const double length = e.length + std::sqrt(double(di * di + dj * dj + dk * dk));
          const auto [it, fresh] = nodes.try_emplace(d, Node{ridge, length, e.voxel, false});
          Node& m = it->second;
          if (!fresh) {
            if (m.done || !(ridge < m.ridge || (ridge == m.ridge && length < m.length))) continue;
            m = {ridge, length, e.voxel, false};
          }
          heap.push({ridge, length, d});
        }
      }
    }
  }
  throw Error(ErrorCode::kInternal, "descent search found no lower voxel from an admissible one");
}

}  // namespace ghpf::detail
