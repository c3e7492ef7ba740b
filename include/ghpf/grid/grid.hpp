// SPDX-License-Identifier: Apache-2.0
// Grid geometry and cell-centred fields in D = 2 or 3 dimensions, in nav2/REP-103 conventions
// (x east, y north, z up; docs/conventions.md). One template per idea, written once for both
// dimensions (deal.II's Point<dim>), with the named aliases the rest of ghpf reads:
// Vec2/Vec3, CellIndex/VoxelIndex, GridGeometry/VolumeGeometry, Field<T>/VolumeField<T>.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ghpf {

/// The named components of a point: x, y (and z). Specialised per dimension so that points keep
/// their names (`p.x`) and brace initialisation (`Vec2{1.0, 2.0}`).
template <int D>
struct VecComponents;
template <>
struct VecComponents<2> {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const VecComponents&, const VecComponents&) = default;
};
template <>
struct VecComponents<3> {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const VecComponents&, const VecComponents&) = default;
};

/// A point or vector in world metres, or in grid units where stated.
template <int D>
struct Vec : VecComponents<D> {
  static_assert(D == 2 || D == 3, "ghpf plans in 2 or 3 dimensions");
  static constexpr int dim = D;

  double operator[](int axis) const {
    if constexpr (D == 2) {
      return axis == 0 ? this->x : this->y;
    } else {
      return axis == 0 ? this->x : (axis == 1 ? this->y : this->z);
    }
  }
  double& operator[](int axis) {
    if constexpr (D == 2) {
      return axis == 0 ? this->x : this->y;
    } else {
      return axis == 0 ? this->x : (axis == 1 ? this->y : this->z);
    }
  }
  friend Vec operator+(Vec a, const Vec& b) {
    for (int axis = 0; axis < D; ++axis) a[axis] += b[axis];
    return a;
  }
  friend Vec operator-(Vec a, const Vec& b) {
    for (int axis = 0; axis < D; ++axis) a[axis] -= b[axis];
    return a;
  }
  friend Vec operator*(double s, Vec a) {
    for (int axis = 0; axis < D; ++axis) a[axis] = s * a[axis];
    return a;
  }
  friend bool operator==(const Vec&, const Vec&) = default;
};

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

template <int D>
double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = a.x * b.x + a.y * b.y;
  if constexpr (D == 3) s += a.z * b.z;
  return s;
}
/// Euclidean length; std::hypot in 2D (no overflow for huge components).
template <int D>
double norm(const Vec<D>& a) {
  if constexpr (D == 2) {
    return std::hypot(a.x, a.y);
  } else {
    return std::sqrt(dot(a, a));
  }
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// The named components of a cell index: i east (column), j north (row from the south edge)
/// and k up (layer from the bottom).
template <int D>
struct IndexComponents;
template <>
struct IndexComponents<2> {
  int i = 0;
  int j = 0;
  friend bool operator==(const IndexComponents&, const IndexComponents&) = default;
};
template <>
struct IndexComponents<3> {
  int i = 0;
  int j = 0;
  int k = 0;
  friend bool operator==(const IndexComponents&, const IndexComponents&) = default;
};

/// The index of a cell (a voxel in 3D).
template <int D>
struct Index : IndexComponents<D> {
  static constexpr int dim = D;

  int operator[](int axis) const {
    if constexpr (D == 2) {
      return axis == 0 ? this->i : this->j;
    } else {
      return axis == 0 ? this->i : (axis == 1 ? this->j : this->k);
    }
  }
  int& operator[](int axis) {
    if constexpr (D == 2) {
      return axis == 0 ? this->i : this->j;
    } else {
      return axis == 0 ? this->i : (axis == 1 ? this->j : this->k);
    }
  }
  friend bool operator==(const Index&, const Index&) = default;
};

using CellIndex = Index<2>;
using VoxelIndex = Index<3>;

/// "(i, j)" or "(i, j, k)", for messages.
template <int D>
std::string index_text(const Index<D>& c) {
  std::string text(1, '(');
  for (int axis = 0; axis < D; ++axis) {
    if (axis > 0) text.append(", ");
    text.append(std::to_string(c[axis]));
  }
  return text.append(")");
}

/// What a grid's elements and the grid itself are called in messages: "cell" of a "map" in 2D,
/// "voxel" of a "volume" in 3D.
template <int D>
inline constexpr const char* kCellWord = D == 2 ? "cell" : "voxel";
template <int D>
inline constexpr const char* kGridWord = D == 2 ? "map" : "volume";

/// The size and placement fields of a grid, named per dimension.
template <int D>
struct GeometryComponents;
template <>
struct GeometryComponents<2> {
  int nx = 0;               ///< cells along x (columns)
  int ny = 0;               ///< cells along y (rows)
  double resolution = 1.0;  ///< metres per cell side
  Vec2 origin{};            ///< world position of the lower-left corner of cell (0, 0), metres
};
template <>
struct GeometryComponents<3> {
  int nx = 0;               ///< voxels along x (east)
  int ny = 0;               ///< voxels along y (north)
  int nz = 0;               ///< voxels along z (up)
  double resolution = 1.0;  ///< metres per voxel side
  Vec3 origin{};            ///< world position of the lower south-west corner of voxel (0, 0, 0)
};

/// Size and placement of a regular grid of square cells (cubic voxels). Cell c covers
/// origin + [c.i, c.i + 1) x [c.j, c.j + 1) (x [c.k, c.k + 1)) times the resolution. Cells are
/// stored in C order of an (nz,) ny, nx array: row 0 the south edge, layer 0 the bottom.
template <int D>
struct Geometry : GeometryComponents<D> {
  static constexpr int dim = D;

  /// Cells along `axis` (0 = x, 1 = y, 2 = z).
  int extent(int axis) const {
    if constexpr (D == 2) {
      return axis == 0 ? this->nx : this->ny;
    } else {
      return axis == 0 ? this->nx : (axis == 1 ? this->ny : this->nz);
    }
  }
  std::size_t cell_count() const {
    std::size_t n = 1;
    for (int axis = 0; axis < D; ++axis) n *= static_cast<std::size_t>(extent(axis));
    return n;
  }
  /// Cells per layer (nx * ny): the stride of z in 3D, the whole map in 2D.
  std::size_t layer_size() const {
    return static_cast<std::size_t>(this->nx) * static_cast<std::size_t>(this->ny);
  }
  /// The linear stride of a step along `axis`.
  std::size_t stride(int axis) const {
    return axis == 0 ? 1 : (axis == 1 ? static_cast<std::size_t>(this->nx) : layer_size());
  }
  /// Linear index of c: row-major, a[j][i] in 2D and a[k][j][i] in 3D.
  std::size_t index(const Index<D>& c) const {
    std::size_t n = static_cast<std::size_t>(c[D - 1]);
    for (int axis = D - 2; axis >= 0; --axis) {
      n = n * static_cast<std::size_t>(extent(axis)) + static_cast<std::size_t>(c[axis]);
    }
    return n;
  }
  template <class... I>
  std::size_t index(I... c) const {
    static_assert(sizeof...(I) == D, "one coordinate per dimension");
    return index(Index<D>{{static_cast<int>(c)...}});
  }
  Index<D> cell_of_index(std::size_t n) const {
    Index<D> c{};
    for (int axis = 0; axis < D - 1; ++axis) {
      const auto e = static_cast<std::size_t>(extent(axis));
      c[axis] = static_cast<int>(n % e);
      n /= e;
    }
    c[D - 1] = static_cast<int>(n);
    return c;
  }
  bool contains(const Index<D>& c) const {
    for (int axis = 0; axis < D; ++axis) {
      if (c[axis] < 0 || c[axis] >= extent(axis)) return false;
    }
    return true;
  }
  /// World position of the centre of cell c, metres.
  Vec<D> cell_center(const Index<D>& c) const {
    Vec<D> p{};
    for (int axis = 0; axis < D; ++axis) {
      p[axis] = this->origin[axis] + (c[axis] + 0.5) * this->resolution;
    }
    return p;
  }
  /// World metres to continuous grid coordinates (cell c spans [c.i, c.i + 1) x ...).
  Vec<D> world_to_grid(const Vec<D>& p) const {
    Vec<D> g{};
    for (int axis = 0; axis < D; ++axis) {
      g[axis] = (p[axis] - this->origin[axis]) / this->resolution;
    }
    return g;
  }
  Vec<D> grid_to_world(const Vec<D>& g) const {
    Vec<D> p{};
    for (int axis = 0; axis < D; ++axis) p[axis] = this->origin[axis] + g[axis] * this->resolution;
    return p;
  }
  /// The cell holding world point p; nullopt outside [origin, origin + n * resolution]. A point
  /// on an upper edge (face) of the grid belongs to the last cell along that axis.
  std::optional<Index<D>> cell_at(const Vec<D>& p) const { return cell_at_grid(world_to_grid(p)); }
  /// The same for a point in continuous grid coordinates (see world_to_grid).
  std::optional<Index<D>> cell_at_grid(const Vec<D>& g) const {
    Index<D> c{};
    for (int axis = 0; axis < D; ++axis) {
      // Written so that NaN fails the comparison and lands outside.
      if (!(g[axis] >= 0.0 && g[axis] <= extent(axis))) return std::nullopt;
      c[axis] = std::min(static_cast<int>(std::floor(g[axis])), extent(axis) - 1);
    }
    return c;
  }
  /// World extent of the grid: the lower (south-west, bottom) and upper corners, metres.
  Vec<D> lower_corner() const { return this->origin; }
  Vec<D> upper_corner() const {
    Vec<D> p{};
    for (int axis = 0; axis < D; ++axis) {
      p[axis] = this->origin[axis] + extent(axis) * this->resolution;
    }
    return p;
  }
};

using GridGeometry = Geometry<2>;
using VolumeGeometry = Geometry<3>;

/// A scalar or vector quantity per cell, in the geometry's C order (row 0 the south edge,
/// layer 0 the bottom). Field<T> is a 2D map, Field<T, 3> (VolumeField<T>) a volume.
template <class T, int D = 2>
class Field {
 public:
  static constexpr int dim = D;

  Field() = default;
  explicit Field(Geometry<D> geometry, T fill = T{})
      : geometry_(geometry), data_(geometry.cell_count(), fill) {}
  Field(Geometry<D> geometry, std::vector<T> data) : geometry_(geometry), data_(std::move(data)) {}

  const Geometry<D>& geometry() const { return geometry_; }
  Geometry<D>& geometry() { return geometry_; }
  int nx() const { return geometry_.nx; }
  int ny() const { return geometry_.ny; }
  int nz() const {
    static_assert(D == 3, "a map has no layers");
    return geometry_.nz;
  }
  std::size_t size() const { return data_.size(); }

  template <class... I>
  T& operator()(I... c) {
    return data_[geometry_.index(c...)];
  }
  template <class... I>
  const T& operator()(I... c) const {
    return data_[geometry_.index(c...)];
  }
  T& operator[](const Index<D>& c) { return data_[geometry_.index(c)]; }
  const T& operator[](const Index<D>& c) const { return data_[geometry_.index(c)]; }

  std::span<T> values() { return data_; }
  std::span<const T> values() const { return data_; }
  std::vector<T>& storage() { return data_; }
  const std::vector<T>& storage() const { return data_; }

 private:
  Geometry<D> geometry_{};
  std::vector<T> data_;
};

template <class T>
using VolumeField = Field<T, 3>;

/// P(x): fitness of each cell for the task, in [0, 1]; 0 = forbidden (the set Omega_o, eq. 1).
template <int D>
using Fitness = Field<double, D>;
using FitnessMap = Fitness<2>;
using FitnessVolume = Fitness<3>;

}  // namespace ghpf
