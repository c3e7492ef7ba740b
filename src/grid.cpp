// SPDX-License-Identifier: Apache-2.0
#include "ghpf/grid.hpp"

namespace ghpf {

std::optional<CellIndex> GridGeometry::cell_at(Vec2 p) const {
  return cell_at_grid(world_to_grid(p));
}

std::optional<CellIndex> GridGeometry::cell_at_grid(Vec2 g) const {
  // Written so that NaN fails every comparison and lands outside.
  if (!(g.x >= 0.0 && g.y >= 0.0 && g.x <= nx && g.y <= ny)) return std::nullopt;
  // A point exactly on the east or north edge belongs to the last cell.
  const int i = std::min(static_cast<int>(std::floor(g.x)), nx - 1);
  const int j = std::min(static_cast<int>(std::floor(g.y)), ny - 1);
  return CellIndex{i, j};
}

}  // namespace ghpf
