// SPDX-License-Identifier: Apache-2.0
// The navigation policy u = -grad V (eq. 11) over the whole workspace.
#pragma once

#include "ghpf/grid.hpp"
#include "ghpf/potential.hpp"

namespace ghpf {

/// u = -grad V built from the discrete face gradients of the solved field. Face-normal
/// components are -(V_b - V_a)/h at faces between admissible cells and exactly 0 at faces that
/// touch a forbidden or excluded cell, so u has no component into a wall (the discrete form of
/// Prop. 1's tangential motion). Inside a cell the normal components are interpolated linearly
/// between opposite faces and across neighbouring face rows (a staggered, MAC-grid layout).
class PolicyField {
 public:
  /// Keeps a reference to `potential`, which must outlive the policy.
  explicit PolicyField(const Potential& potential);

  /// u at a point in continuous grid coordinates, in units of 1/cell. Zero outside admissible
  /// cells.
  Vec2 at_grid(Vec2 g) const;

  /// u at every cell centre in world units (1/m): the central difference of the face values.
  /// Zero in forbidden and excluded cells. Written by `ghpf plan --policy`.
  Field<Vec2> at_cell_centres() const;

  const GridGeometry& geometry() const { return geometry_; }

 private:
  double ux_face(int i_face, int j) const;  // at x = i_face, row j (i_face in 0..nx)
  double uy_face(int i, int j_face) const;  // at y = j_face, column i

  GridGeometry geometry_;
  std::vector<double> ux_;  // (nx + 1) x ny, grid units
  std::vector<double> uy_;  // nx x (ny + 1), grid units
  const Field<CellState>* state_ = nullptr;
};

}  // namespace ghpf
