// SPDX-License-Identifier: Apache-2.0
#include "ghpf/volume_policy.hpp"

#include <cmath>

namespace ghpf {

VolumePolicy::VolumePolicy(const VolumePotential& potential)
    : geometry_(potential.v.geometry()), potential_(&potential) {}

double VolumePolicy::face(int axis, VoxelIndex c) const {
  VoxelIndex d = c;
  d[axis] += 1;
  if (!admissible(c) || !admissible(d)) return 0.0;  // a wall or the boundary: zero flux
  return -(potential_->v[d] - potential_->v[c]);
}

Vec3 VolumePolicy::at_grid(Vec3 g) const {
  const std::optional<VoxelIndex> cell = geometry_.voxel_at_grid(g);
  if (!cell || !admissible(*cell)) return {};
  Vec3 u{};
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3;  // the two tangential axes
    const int c = (axis + 2) % 3;
    const double tb = g[b] - (*cell)[b];
    const double tc = g[c] - (*cell)[c];
    const double wb = std::abs(tb - 0.5);
    const double wc = std::abs(tc - 0.5);
    const int db = tb >= 0.5 ? 1 : -1;
    const int dc = tc >= 0.5 ? 1 : -1;
    // The normal component on the face at coordinate `f` of this axis, blended with the faces
    // beside it in the tangential directions; a closed neighbour face mirrors the own value.
    auto normal_at = [&](int f) {
      VoxelIndex below = *cell;
      below[axis] = f - 1;
      VoxelIndex above = below;
      above[axis] = f;
      if (!admissible(below) || !admissible(above)) return 0.0;
      const double own = face(axis, below);
      auto shifted = [&](int sb, int sc, bool& open) {
        VoxelIndex lo = below;
        lo[b] += sb;
        lo[c] += sc;
        VoxelIndex hi = lo;
        hi[axis] = f;
        open = admissible(lo) && admissible(hi);
        return open ? face(axis, lo) : own;
      };
      bool open_b = false;
      bool open_c = false;
      bool open_bc = false;
      const double vb = shifted(db, 0, open_b);
      const double vc = shifted(0, dc, open_c);
      double vbc = shifted(db, dc, open_bc);
      if (!open_bc) vbc = 0.5 * (vb + vc);
      return (1.0 - wb) * (1.0 - wc) * own + wb * (1.0 - wc) * vb + (1.0 - wb) * wc * vc +
             wb * wc * vbc;
    };
    const double t = g[axis] - (*cell)[axis];  // position inside the voxel, [0, 1]
    u[axis] = (1.0 - t) * normal_at((*cell)[axis]) + t * normal_at((*cell)[axis] + 1);
  }
  return u;
}

Vec3 VolumePolicy::at_voxel_centre(VoxelIndex c) const {
  if (!admissible(c)) return {};
  const double half_inv_h = 0.5 / geometry_.resolution;
  Vec3 u{};
  for (int axis = 0; axis < 3; ++axis) {
    VoxelIndex below = c;
    below[axis] -= 1;
    u[axis] = half_inv_h * (face(axis, below) + face(axis, c));
  }
  return u;
}

}  // namespace ghpf
