// SPDX-License-Identifier: Apache-2.0
// NumPy views over maps' and volumes' fields and points, written once for D = 2 and 3, and the
// dispatch on P's dimension that the drift and simulate functions share (a ghpf.Map or (ny, nx)
// array plans on a map, a ghpf.Volume or (nz, ny, nx) array in a volume).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "ghpf/error.hpp"
#include "ghpf/grid/grid.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "maps.hpp"

namespace ghpf::python {

namespace py = pybind11;

static_assert(sizeof(Vec2) == 2 * sizeof(double) && sizeof(Vec3) == 3 * sizeof(double),
              "points are viewed as rows of doubles");

/// An (ny, nx) or (nz, ny, nx) array over a scalar field, with a trailing axis of D for a field
/// of Vec<D> ([..., 0] = x). `owner` keeps the storage alive; read-only unless `writable`.
template <class T, int D>
py::array grid_view(Field<T, D>& field, py::handle owner, bool writable) {
  constexpr bool kVector = std::is_same_v<T, Vec<D>>;
  using Element = std::conditional_t<kVector, double, T>;
  const Geometry<D>& g = field.geometry();
  std::vector<py::ssize_t> shape;
  std::vector<py::ssize_t> strides;
  py::ssize_t stride = sizeof(T);
  if constexpr (kVector) {
    shape.push_back(D);
    strides.push_back(sizeof(double));
  }
  for (int axis = 0; axis < D; ++axis) {
    shape.insert(shape.begin(), g.extent(axis));
    strides.insert(strides.begin(), stride);
    stride *= g.extent(axis);
  }
  py::array a(py::dtype::of<Element>(), shape, strides,
              reinterpret_cast<const Element*>(field.storage().data()), owner);
  if (!writable) {
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  }
  return a;
}

/// A read-only (N, D) float64 array over world points; `owner` holds them.
template <int D>
py::array points_view_of(const std::vector<Vec<D>>& points, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(points.size());
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a(py::dtype::of<double>(), {n, py::ssize_t{D}}, {D * d, d},
              points.empty() ? nullptr : &points.front().x, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A writable array that takes over a field (no copy), as grid_view lays it out.
template <class T, int D>
py::array take_grid_field(Field<T, D>&& field) {
  auto owned = std::make_unique<Field<T, D>>(std::move(field));
  const py::capsule owner(owned.get(), [](void* f) { delete static_cast<Field<T, D>*>(f); });
  Field<T, D>& f = *owned.release();  // the capsule owns it now
  return grid_view(f, owner, true);
}

/// A world point from a D-sequence, metres; Error(kUsage) naming `what` otherwise (a map's as
/// point_from has it).
template <int D>
Vec<D> point_of(const py::handle& object, const char* what) {
  if constexpr (D == 2) {
    return point_from(object, what);
  } else {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
    if (!a || a.ndim() != 1 || a.size() != 3) {
      throw Error(ErrorCode::kUsage, std::string(what) + " must be a point (x, y, z) in metres");
    }
    return {a.at(0), a.at(1), a.at(2)};
  }
}

/// Whether P is a volume: a ghpf.Volume, or an array-like of three dimensions.
inline bool is_volume(const py::handle& p) {
  if (py::isinstance<io::LoadedVolume>(p)) return true;
  return py::module_::import("numpy").attr("ndim")(p).cast<int>() == 3;
}

/// P as a volume, as solve_volume takes it: a ghpf.Volume in place, or a 3D array copied once
/// by ghpf.Volume's own constructor (its checks, its messages), placed by `resolution`, metres,
/// and `origin`, (x, y, z) metres, which a ghpf.Volume refuses (it places itself).
class VolumeInput {
 public:
  VolumeInput(const py::handle& p, const std::optional<double>& resolution,
              const py::object& origin) {
    if (py::isinstance<io::LoadedVolume>(p)) {
      if (resolution || !origin.is_none()) {
        throw Error(ErrorCode::kUsage, std::string(resolution ? "resolution" : "origin") +
                                           " applies to P given as an array; a ghpf.Volume "
                                           "places itself");
      }
      holder_ = py::reinterpret_borrow<py::object>(p);
    } else {
      const auto place = origin.is_none() ? std::tuple<double, double, double>{0.0, 0.0, 0.0}
                                          : origin.cast<std::tuple<double, double, double>>();
      holder_ = py::type::of<io::LoadedVolume>()(p, resolution.value_or(1.0), place);
    }
    // Taken now, with the GIL: the solve reads it with the GIL released.
    volume_ = &holder_.cast<const io::LoadedVolume&>().fitness;
  }
  const FitnessVolume& volume() const { return *volume_; }

 private:
  py::object holder_;  // the ghpf.Volume, alive as long as this
  const FitnessVolume* volume_ = nullptr;
};

/// Calls f with P as a map (FitnessMap, from FitnessArg) or a volume (FitnessVolume, from
/// VolumeInput), by P's dimension; `origin` is (x, y) or (x, y, z) accordingly.
template <class F>
py::object on_fitness(const py::handle& p, const std::optional<double>& resolution,
                      const py::object& origin, F&& f) {
  if (is_volume(p)) {
    const VolumeInput volume(p, resolution, origin);
    return f(volume.volume());
  }
  std::optional<std::pair<double, double>> place;
  if (!origin.is_none()) place = origin.cast<std::pair<double, double>>();
  const FitnessArg map(p, resolution, place);
  return f(map.map());
}

}  // namespace ghpf::python
