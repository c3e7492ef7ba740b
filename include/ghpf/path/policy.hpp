// SPDX-License-Identifier: Apache-2.0
// The navigation policy u = -grad V (eq. 11) over the whole workspace, on staggered faces, in
// 2D (PolicyField) and 3D (VolumePolicy) from one template.
#pragma once

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf {

/// u = -grad V built from the discrete face gradients of the solved field. The normal component
/// on a face between two admissible cells is -(V_b - V_a)/h, exactly 0 on a face that touches a
/// forbidden or excluded cell or the grid's edge, so u has no component into a wall (the
/// discrete form of Prop. 1's tangential motion). Inside a cell each component is linear
/// between the cell's own two faces across its axis (so it vanishes on a wall face) and
/// interpolated across the neighbouring faces in the tangential axes where those are open (the
/// cell's own value mirrored where they are not): a staggered, MAC-grid layout. The face values
/// are computed from V on demand, so the policy costs no memory beyond the potential.
template <int D>
class Policy {
 public:
  /// Keeps a reference to `potential`, which must outlive the policy.
  explicit Policy(const BasicPotential<D>& potential);

  /// u at a point in continuous grid coordinates, in units of 1/cell. Zero outside admissible
  /// cells.
  Vec<D> at_grid(const Vec<D>& g) const;

  /// u at the centre of cell c in world units (1/m): the mean of its two faces per axis. Zero in
  /// forbidden and excluded cells.
  Vec<D> at_cell_centre(const Index<D>& c) const;

  /// u at every cell centre (at_cell_centre): written by `ghpf plan --policy`.
  Field<Vec<D>, D> at_cell_centres() const;

  /// -(V(c + e_axis) - V(c)) on the face above cell c along `axis`, in 1/cell; 0 where the face
  /// is closed (an end not admissible or outside the grid).
  double face(int axis, const Index<D>& c) const;

  const Geometry<D>& geometry() const { return geometry_; }

 private:
  bool admissible(const Index<D>& c) const {
    return geometry_.contains(c) && is_admissible(potential_->state[c]);
  }
  double normal_at(int axis, const Index<D>& cell, int f, const Vec<D>& t) const;

  Geometry<D> geometry_;
  const BasicPotential<D>* potential_ = nullptr;
};

using PolicyField = Policy<2>;
using VolumePolicy = Policy<3>;

}  // namespace ghpf
