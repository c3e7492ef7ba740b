// SPDX-License-Identifier: Apache-2.0
// The navigation policy u = -grad V (eq. 11) in a volume, on staggered faces.
#pragma once

#include "ghpf/volume.hpp"
#include "ghpf/volume_potential.hpp"

namespace ghpf {

/// u = -grad V from the discrete face gradients, as PolicyField does in 2D: the normal component
/// on a face between two admissible voxels is -(V_b - V_a)/h, exactly 0 on a face that touches
/// a forbidden or excluded voxel or the volume's boundary. Inside a voxel each component is
/// linear between the voxel's own two faces across its axis (so it vanishes on a wall face) and
/// bilinear across the neighbouring faces in the two other axes where those are open (the
/// voxel's own value mirrored where they are not). The face values are computed from V on
/// demand, so the policy costs no memory beyond the potential.
class VolumePolicy {
 public:
  /// Keeps a reference to `potential`, which must outlive the policy.
  explicit VolumePolicy(const VolumePotential& potential);

  /// u at a point in continuous grid coordinates, in units of 1/voxel. Zero outside admissible
  /// voxels.
  Vec3 at_grid(Vec3 g) const;

  /// u at the centre of voxel c in world units (1/m): the mean of its two faces per axis. Zero in
  /// forbidden and excluded voxels.
  Vec3 at_voxel_centre(VoxelIndex c) const;

  /// -(V(c + e_axis) - V(c)) on the face above voxel c along `axis`, in 1/voxel; 0 where the face
  /// is closed (an end not admissible or outside the volume).
  double face(int axis, VoxelIndex c) const;

  const VolumeGeometry& geometry() const { return geometry_; }

 private:
  bool admissible(VoxelIndex c) const {
    return geometry_.contains(c) && is_admissible(potential_->state[c]);
  }

  VolumeGeometry geometry_;
  const VolumePotential* potential_ = nullptr;
};

}  // namespace ghpf
