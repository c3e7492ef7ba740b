// SPDX-License-Identifier: Apache-2.0
#include "ghpf/policy.hpp"

#include <cmath>
#include <optional>

namespace ghpf {

namespace {

bool admissible_at(const Field<CellState>& s, int i, int j) {
  return i >= 0 && j >= 0 && i < s.nx() && j < s.ny() && is_admissible(s(i, j));
}

}  // namespace

PolicyField::PolicyField(const Potential& potential)
    : geometry_(potential.v.geometry()), state_(&potential.state) {
  const int nx = geometry_.nx;
  const int ny = geometry_.ny;
  const Field<double>& v = potential.v;
  const Field<CellState>& s = potential.state;
  ux_.assign(static_cast<std::size_t>(nx + 1) * ny, 0.0);
  uy_.assign(static_cast<std::size_t>(nx) * (ny + 1), 0.0);
  // Face-normal components of u = -grad V from the discrete gradient across each face. A face
  // that touches a non-admissible cell, or the map edge, carries nothing (zero flux, Prop. 1).
  for (int j = 0; j < ny; ++j) {
    for (int f = 1; f < nx; ++f) {
      if (admissible_at(s, f - 1, j) && admissible_at(s, f, j)) {
        ux_[static_cast<std::size_t>(j) * (nx + 1) + f] = -(v(f, j) - v(f - 1, j));
      }
    }
  }
  for (int f = 1; f < ny; ++f) {
    for (int i = 0; i < nx; ++i) {
      if (admissible_at(s, i, f - 1) && admissible_at(s, i, f)) {
        uy_[static_cast<std::size_t>(f) * nx + i] = -(v(i, f) - v(i, f - 1));
      }
    }
  }
}

double PolicyField::ux_face(int i_face, int j) const {
  return ux_[static_cast<std::size_t>(j) * (geometry_.nx + 1) + i_face];
}

double PolicyField::uy_face(int i, int j_face) const {
  return uy_[static_cast<std::size_t>(j_face) * geometry_.nx + i];
}

Vec2 PolicyField::at_grid(Vec2 g) const {
  const int nx = geometry_.nx;
  const int ny = geometry_.ny;
  const std::optional<CellIndex> cell = geometry_.cell_at_grid(g);
  if (!cell) return {};
  const int i = cell->i;
  const int j = cell->j;
  const Field<CellState>& s = *state_;
  if (!is_admissible(s(i, j))) return {};
  const double tx = g.x - i;  // position inside the cell, [0, 1]
  const double ty = g.y - j;

  // Normal components are linear between the cell's own opposite faces, so they vanish on a
  // wall face. Tangential variation blends in the neighbouring face row/column only where that
  // face is open; otherwise the cell's own value is mirrored (slip along the wall).
  const double wy = std::abs(ty - 0.5);
  const int jn = ty >= 0.5 ? j + 1 : j - 1;
  auto ux_at = [&](int f) {
    const double own = ux_face(f, j);
    if (f == 0 || f == nx || !admissible_at(s, f - 1, j) || !admissible_at(s, f, j)) return 0.0;
    const bool open = admissible_at(s, f - 1, jn) && admissible_at(s, f, jn);
    return open ? (1.0 - wy) * own + wy * ux_face(f, jn) : own;
  };
  const double wx = std::abs(tx - 0.5);
  const int in = tx >= 0.5 ? i + 1 : i - 1;
  auto uy_at = [&](int f) {
    const double own = uy_face(i, f);
    if (f == 0 || f == ny || !admissible_at(s, i, f - 1) || !admissible_at(s, i, f)) return 0.0;
    const bool open = admissible_at(s, in, f - 1) && admissible_at(s, in, f);
    return open ? (1.0 - wx) * own + wx * uy_face(in, f) : own;
  };
  return {(1.0 - tx) * ux_at(i) + tx * ux_at(i + 1), (1.0 - ty) * uy_at(j) + ty * uy_at(j + 1)};
}

Field<Vec2> PolicyField::at_cell_centres() const {
  Field<Vec2> u(geometry_, Vec2{});
  const double inv_h = 1.0 / geometry_.resolution;
  for (int j = 0; j < geometry_.ny; ++j) {
    for (int i = 0; i < geometry_.nx; ++i) {
      if (!is_admissible((*state_)(i, j))) continue;
      u(i, j) = {0.5 * (ux_face(i, j) + ux_face(i + 1, j)) * inv_h,
                 0.5 * (uy_face(i, j) + uy_face(i, j + 1)) * inv_h};
    }
  }
  return u;
}

}  // namespace ghpf
