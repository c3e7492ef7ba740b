// SPDX-License-Identifier: Apache-2.0
#include "arrays.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/limits.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::python {
namespace {

// Points and vectors are handed to NumPy as pairs (triples) of doubles in place.
static_assert(std::is_standard_layout_v<Vec2> && sizeof(Vec2) == 2 * sizeof(double) &&
              offsetof(Vec2, y) == sizeof(double));
static_assert(std::is_standard_layout_v<Vec3> && sizeof(Vec3) == 3 * sizeof(double));

void make_read_only(py::array& a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

py::ssize_t ssize(int n) {
  return static_cast<py::ssize_t>(n);
}

}  // namespace

template <class T, int D>
py::array field_view(Field<T, D>& field, py::handle owner, bool writable) {
  using Element = std::conditional_t<std::is_enum_v<T>, std::uint8_t, T>;
  static_assert(sizeof(Element) == sizeof(T));
  const Geometry<D>& g = field.geometry();
  // C order: the last axis (x) varies fastest, so the shape is the extents reversed.
  std::vector<py::ssize_t> shape(D), strides(D);
  py::ssize_t stride = static_cast<py::ssize_t>(sizeof(T));
  for (int axis = 0; axis < D; ++axis) {
    shape[D - 1 - axis] = ssize(g.extent(axis));
    strides[D - 1 - axis] = stride;
    stride *= ssize(g.extent(axis));
  }
  py::array a(py::dtype::of<Element>(), shape, strides,
              reinterpret_cast<const Element*>(field.storage().data()), owner);
  if (!writable) make_read_only(a);
  return a;
}

template py::array field_view(Field<double>&, py::handle, bool);
template py::array field_view(Field<CellState>&, py::handle, bool);
template py::array field_view(Field<int>&, py::handle, bool);
template py::array field_view(VolumeField<double>&, py::handle, bool);
template py::array field_view(VolumeField<CellState>&, py::handle, bool);

template <class T>
py::array take_field(Field<T>&& field) {
  auto owned = std::make_unique<Field<T>>(std::move(field));
  const py::capsule owner(owned.get(), [](void* f) { delete static_cast<Field<T>*>(f); });
  Field<T>& f = *owned.release();  // the capsule owns it now
  return field_view(f, owner, true);
}

template py::array take_field(Field<double>&&);
template py::array take_field(Field<int>&&);

py::array cells_view(const std::vector<CellIndex>& cells, py::handle owner) {
  static_assert(std::is_standard_layout_v<CellIndex> && sizeof(CellIndex) == 2 * sizeof(int) &&
                offsetof(CellIndex, j) == sizeof(int) && sizeof(int) == sizeof(std::int32_t));
  const auto n = static_cast<py::ssize_t>(cells.size());
  const auto s = static_cast<py::ssize_t>(sizeof(std::int32_t));
  py::array a(py::dtype::of<std::int32_t>(), {n, py::ssize_t{2}}, {2 * s, s},
              cells.empty() ? nullptr : reinterpret_cast<const std::int32_t*>(&cells.front().i),
              owner);
  make_read_only(a);
  return a;
}

template <int D>
py::array points_view(const std::vector<Vec<D>>& points, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(points.size());
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a(py::dtype::of<double>(), {n, py::ssize_t{D}}, {D * d, d},
              points.empty() ? nullptr : &points.front().x, owner);
  make_read_only(a);
  return a;
}

template py::array points_view(const std::vector<Vec2>&, py::handle);
template py::array points_view(const std::vector<Vec3>&, py::handle);

template <int D>
py::array vector_field_view(Field<Vec<D>, D>& field, py::handle owner, bool writable) {
  static_assert(sizeof(Vec<D>) == D * sizeof(double), "a vector is D doubles");
  const Geometry<D>& g = field.geometry();
  // C order with the components last: shape (..., nx, D), x varying fastest after them.
  std::vector<py::ssize_t> shape(D + 1), strides(D + 1);
  auto stride = static_cast<py::ssize_t>(sizeof(double));
  shape[D] = D;
  strides[D] = stride;
  stride *= D;
  for (int axis = 0; axis < D; ++axis) {
    shape[D - 1 - axis] = ssize(g.extent(axis));
    strides[D - 1 - axis] = stride;
    stride *= ssize(g.extent(axis));
  }
  py::array a(py::dtype::of<double>(), shape, strides, &field.storage().front().x, owner);
  if (!writable) make_read_only(a);
  return a;
}

template <int D>
py::array take_vector_field(Field<Vec<D>, D>&& field) {
  using F = Field<Vec<D>, D>;
  auto owned = std::make_unique<F>(std::move(field));
  const py::capsule owner(owned.get(), [](void* f) { delete static_cast<F*>(f); });
  F& f = *owned.release();  // the capsule owns it now
  return vector_field_view(f, owner, true);
}

template py::array vector_field_view(Field<Vec2>&, py::handle, bool);
template py::array vector_field_view(Field<Vec3, 3>&, py::handle, bool);
template py::array take_vector_field(Field<Vec2>&&);
template py::array take_vector_field(Field<Vec3, 3>&&);

template <int D>
std::vector<Vec<D>> points_from(const py::handle& array, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 2 || a.shape(1) != D) {
    throw Error(ErrorCode::kUsage, std::string(what) + " must be an (N, " + std::to_string(D) +
                                       ") array of " + (D == 2 ? "x, y" : "x, y, z") +
                                       " in metres");
  }
  std::vector<Vec<D>> points(static_cast<std::size_t>(a.shape(0)));
  const double* data = a.data();
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int axis = 0; axis < D; ++axis) points[k][axis] = data[D * k + axis];
  }
  return points;
}

template std::vector<Vec2> points_from<2>(const py::handle&, const char*);
template std::vector<Vec3> points_from<3>(const py::handle&, const char*);

template <int D>
Vec<D> point_from(const py::handle& object, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!a || a.size() != D || a.ndim() != 1) {
    throw Error(ErrorCode::kUsage, std::string(what) + " must be a point " +
                                       (D == 2 ? "(x, y)" : "(x, y, z)") + " in metres");
  }
  Vec<D> p;
  for (int axis = 0; axis < D; ++axis) p[axis] = a.at(axis);
  return p;
}

template Vec2 point_from<2>(const py::handle&, const char*);
template Vec3 point_from<3>(const py::handle&, const char*);

template <int D>
Field<double, D> field_from_array(const py::handle& array, double resolution, Vec<D> origin,
                                  const char* what) {
  py::module_ numpy = py::module_::import("numpy");
  py::array source = numpy.attr("asarray")(array);
  if (source.ndim() != D || source.size() == 0) {
    throw Error(ErrorCode::kFormat, std::string(what) + " must be a non-empty " +
                                        (D == 2 ? "2D array indexed [row j, column i]"
                                                : "3D array indexed [layer k, row j, column i]") +
                                        ", got shape " +
                                        py::str(source.attr("shape")).cast<std::string>());
  }
  // The array's axes are the grid's in reverse: [j, i] or [k, j, i].
  auto extent = [&](int axis) { return source.shape(D - 1 - axis); };
  if constexpr (D == 2) {
    check_grid_size(extent(0), extent(1), what);
  } else {
    check_volume_size(extent(0), extent(1), extent(2), what);
  }
  Geometry<D> g;
  g.nx = static_cast<int>(extent(0));
  g.ny = static_cast<int>(extent(1));
  if constexpr (D == 3) g.nz = static_cast<int>(extent(2));
  g.resolution = resolution;
  g.origin = origin;
  Field<double, D> f(g);
  // numpy.copyto converts the dtype and walks any strides in the one copy we make; the view
  // into f is dropped before f is returned.
  const py::capsule unowned(&f, [](void*) {});
  numpy.attr("copyto")(field_view(f, unowned, true), source, py::arg("casting") = "same_kind");
  return f;
}

template Field<double, 2> field_from_array<2>(const py::handle&, double, Vec2, const char*);
template Field<double, 3> field_from_array<3>(const py::handle&, double, Vec3, const char*);

template <int D>
Fitness<D> fitness_from_array(const py::handle& array, double resolution, Vec<D> origin) {
  Fitness<D> p = field_from_array(array, resolution, origin, "P");
  validate_fitness(p, "P");
  return p;
}

template FitnessMap fitness_from_array<2>(const py::handle&, double, Vec2);
template FitnessVolume fitness_from_array<3>(const py::handle&, double, Vec3);

}  // namespace ghpf::python
