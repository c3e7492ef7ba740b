// SPDX-License-Identifier: Apache-2.0
// Volume geometry and voxel-centred fields: the 3D counterpart of grid.hpp, in the same
// nav2/REP-103 conventions with z up (docs/conventions.md, "Volumes").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace ghpf {

/// A point or vector in world metres (x east, y north, z up), or in grid units where stated.
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(Vec3 a, Vec3 b) = default;
  double operator[](int axis) const { return axis == 0 ? x : (axis == 1 ? y : z); }
  double& operator[](int axis) { return axis == 0 ? x : (axis == 1 ? y : z); }
};
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double norm(Vec3 a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Voxel index: i east (column), j north (row from the south), k up (layer from the bottom).
struct VoxelIndex {
  int i = 0;
  int j = 0;
  int k = 0;
  friend bool operator==(VoxelIndex a, VoxelIndex b) = default;
  int operator[](int axis) const { return axis == 0 ? i : (axis == 1 ? j : k); }
  int& operator[](int axis) { return axis == 0 ? i : (axis == 1 ? j : k); }
};

/// Size and placement of a regular volume of cubic voxels. Voxel (i, j, k) covers
/// origin + [i, i+1) x [j, j+1) x [k, k+1) times the resolution.
struct VolumeGeometry {
  int nx = 0;               ///< voxels along x (east)
  int ny = 0;               ///< voxels along y (north)
  int nz = 0;               ///< voxels along z (up)
  double resolution = 1.0;  ///< metres per voxel side
  Vec3 origin{};            ///< world position of the lower south-west corner of voxel (0, 0, 0)

  std::size_t voxel_count() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
           static_cast<std::size_t>(nz);
  }
  std::size_t layer_size() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  }
  /// Linear index: C order of an (nz, ny, nx) array, a[k][j][i].
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(nx) +
           static_cast<std::size_t>(i);
  }
  std::size_t index(VoxelIndex c) const { return index(c.i, c.j, c.k); }
  VoxelIndex voxel_of_index(std::size_t n) const {
    const auto sx = static_cast<std::size_t>(nx);
    const auto sy = static_cast<std::size_t>(ny);
    return {static_cast<int>(n % sx), static_cast<int>((n / sx) % sy),
            static_cast<int>(n / (sx * sy))};
  }
  bool contains(VoxelIndex c) const {
    return c.i >= 0 && c.j >= 0 && c.k >= 0 && c.i < nx && c.j < ny && c.k < nz;
  }
  int extent(int axis) const { return axis == 0 ? nx : (axis == 1 ? ny : nz); }
  /// World position of the centre of voxel c, metres.
  Vec3 voxel_center(VoxelIndex c) const { return grid_to_world({c.i + 0.5, c.j + 0.5, c.k + 0.5}); }
  /// World metres to continuous grid coordinates (voxel (i, j, k) spans [i, i+1) x ...).
  Vec3 world_to_grid(Vec3 p) const { return (1.0 / resolution) * (p - origin); }
  Vec3 grid_to_world(Vec3 g) const { return origin + resolution * g; }
  /// The voxel holding world point p; nullopt outside the volume. A point on the upper face of
  /// the volume along an axis belongs to the last voxel, as in 2D.
  std::optional<VoxelIndex> voxel_at(Vec3 p) const { return voxel_at_grid(world_to_grid(p)); }
  std::optional<VoxelIndex> voxel_at_grid(Vec3 g) const;
  Vec3 lower_corner() const { return origin; }
  Vec3 upper_corner() const {
    return origin + resolution * Vec3{static_cast<double>(nx), static_cast<double>(ny),
                                      static_cast<double>(nz)};
  }
};

/// A quantity per voxel, in the C order of an (nz, ny, nx) array (a[k][j][i], k = 0 the bottom).
template <class T>
class VolumeField {
 public:
  VolumeField() = default;
  explicit VolumeField(VolumeGeometry geometry, T fill = T{})
      : geometry_(geometry), data_(geometry.voxel_count(), fill) {}
  VolumeField(VolumeGeometry geometry, std::vector<T> data)
      : geometry_(geometry), data_(std::move(data)) {}

  const VolumeGeometry& geometry() const { return geometry_; }
  VolumeGeometry& geometry() { return geometry_; }
  std::size_t size() const { return data_.size(); }

  T& operator()(int i, int j, int k) { return data_[geometry_.index(i, j, k)]; }
  const T& operator()(int i, int j, int k) const { return data_[geometry_.index(i, j, k)]; }
  T& operator[](VoxelIndex c) { return data_[geometry_.index(c)]; }
  const T& operator[](VoxelIndex c) const { return data_[geometry_.index(c)]; }

  std::span<T> values() { return data_; }
  std::span<const T> values() const { return data_; }
  std::vector<T>& storage() { return data_; }
  const std::vector<T>& storage() const { return data_; }

 private:
  VolumeGeometry geometry_{};
  std::vector<T> data_;
};

/// P per voxel, in [0, 1]; 0 = forbidden (Omega_o, eq. 1).
using FitnessVolume = VolumeField<double>;

/// Throws Error(kInvalidMap) naming the first voxel whose P is NaN, infinite, negative or > 1,
/// and for a non-positive resolution or a non-finite origin.
void validate_fitness(const FitnessVolume& p, std::string_view source = "map");

}  // namespace ghpf
