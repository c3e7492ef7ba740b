// SPDX-License-Identifier: Apache-2.0
// Grid geometry and cell-centred fields in nav2/REP-103 conventions (docs/conventions.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace ghpf {

/// A point or vector in world metres (x east, y north), or in grid units where stated.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};
inline double norm(Vec2 a) {
  return std::hypot(a.x, a.y);
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}

/// Cell index: i is the column (east), j the row counted from the south edge (j = 0 south).
struct CellIndex {
  int i = 0;
  int j = 0;
  friend bool operator==(CellIndex a, CellIndex b) = default;
};

/// Size and placement of a regular grid. Cell (i, j) covers
/// [origin.x + i*res, origin.x + (i+1)*res) x [origin.y + j*res, origin.y + (j+1)*res).
struct GridGeometry {
  int nx = 0;               ///< cells along x (columns)
  int ny = 0;               ///< cells along y (rows)
  double resolution = 1.0;  ///< metres per cell side
  Vec2 origin{};            ///< world position of the lower-left corner of cell (0, 0), metres

  std::size_t cell_count() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  }
  /// Linear index of (i, j): row-major with row 0 the south edge, a[j][i].
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
  std::size_t index(CellIndex c) const { return index(c.i, c.j); }
  CellIndex cell_of_index(std::size_t k) const {
    return {static_cast<int>(k % static_cast<std::size_t>(nx)),
            static_cast<int>(k / static_cast<std::size_t>(nx))};
  }
  bool contains(CellIndex c) const { return c.i >= 0 && c.j >= 0 && c.i < nx && c.j < ny; }
  /// World position of the centre of cell c, metres.
  Vec2 cell_center(CellIndex c) const {
    return {origin.x + (c.i + 0.5) * resolution, origin.y + (c.j + 0.5) * resolution};
  }
  /// World metres to continuous grid coordinates (cell (i, j) spans [i, i+1) x [j, j+1)).
  Vec2 world_to_grid(Vec2 p) const {
    return {(p.x - origin.x) / resolution, (p.y - origin.y) / resolution};
  }
  Vec2 grid_to_world(Vec2 g) const {
    return {origin.x + g.x * resolution, origin.y + g.y * resolution};
  }
  /// The cell holding world point p; nullopt outside [origin, origin + n*res]. A point on the
  /// north or east map edge belongs to the last cell.
  std::optional<CellIndex> cell_at(Vec2 p) const;
  /// The same for a point in continuous grid coordinates (see world_to_grid).
  std::optional<CellIndex> cell_at_grid(Vec2 g) const;
  /// World extent of the map: lower-left and upper-right corners, metres.
  Vec2 lower_left() const { return origin; }
  Vec2 upper_right() const { return {origin.x + nx * resolution, origin.y + ny * resolution}; }
};

/// A scalar or vector quantity per cell, stored row-major with row 0 at the south edge.
template <class T>
class Field {
 public:
  Field() = default;
  explicit Field(GridGeometry geometry, T fill = T{})
      : geometry_(geometry), data_(geometry.cell_count(), fill) {}
  Field(GridGeometry geometry, std::vector<T> data) : geometry_(geometry), data_(std::move(data)) {}

  const GridGeometry& geometry() const { return geometry_; }
  GridGeometry& geometry() { return geometry_; }
  int nx() const { return geometry_.nx; }
  int ny() const { return geometry_.ny; }
  std::size_t size() const { return data_.size(); }

  T& operator()(int i, int j) { return data_[geometry_.index(i, j)]; }
  const T& operator()(int i, int j) const { return data_[geometry_.index(i, j)]; }
  T& operator[](CellIndex c) { return data_[geometry_.index(c)]; }
  const T& operator[](CellIndex c) const { return data_[geometry_.index(c)]; }

  std::span<T> values() { return data_; }
  std::span<const T> values() const { return data_; }
  std::vector<T>& storage() { return data_; }
  const std::vector<T>& storage() const { return data_; }

 private:
  GridGeometry geometry_{};
  std::vector<T> data_;
};

/// P(x): fitness of each cell for the task, in [0, 1]; 0 = forbidden (the set Omega_o, eq. 1).
using FitnessMap = Field<double>;

}  // namespace ghpf
