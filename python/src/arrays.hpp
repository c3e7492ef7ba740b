// SPDX-License-Identifier: Apache-2.0
// NumPy arrays over ghpf's own storage (no copies) and the one copy from a NumPy P into a map or
// a volume. Grids are indexed [row j, column i] in 2D, [layer k, row j, column i] in 3D.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::python {

namespace py = pybind11;

/// An (ny, nx) (or (nz, ny, nx)) array over a field's values; `owner` (the Python object
/// holding the field) is kept alive by the array. Read-only unless `writable`.
template <class T, int D>
py::array field_view(Field<T, D>& field, py::handle owner, bool writable);

/// A read-only (N, 2) (or (N, 3)) float64 array over world points; `owner` holds them.
template <int D>
py::array points_view(const std::vector<Vec<D>>& points, py::handle owner);

/// An (ny, nx, 2) (or (nz, ny, nx, 3)) float64 array over a vector field ([..., 0] = x
/// component); `owner` holds it. Read-only unless `writable`.
template <int D>
py::array vector_field_view(Field<Vec<D>, D>& field, py::handle owner, bool writable);

/// A writable (ny, nx, 2) (or (nz, ny, nx, 3)) float64 array that takes over a vector field.
template <int D>
py::array take_vector_field(Field<Vec<D>, D>&& field);

/// A writable (ny, nx) array that takes over a scalar field (no copy).
template <class T>
py::array take_field(Field<T>&& field);

/// A read-only (N, 2) int32 array of (i, j) over cell indices; `owner` holds them.
py::array cells_view(const std::vector<CellIndex>& cells, py::handle owner);

/// Points from an (N, 2) array-like of world metres (a copy: paths are small).
template <int D = 2>
std::vector<Vec<D>> points_from(const py::handle& array, const char* what);

/// A world point from a 2-sequence (x, y) (or a 3-sequence (x, y, z)) in metres.
template <int D = 2>
Vec<D> point_from(const py::handle& object, const char* what);

/// P from a 2D array-like indexed [j, i] with row 0 the south edge (or a 3D one indexed
/// [k, j, i], layer 0 the bottom): copied once into ghpf's storage, converting any numeric dtype
/// and layout on the way (numpy.copyto). Checked for values in [0, 1] (Error kInvalidMap) like a
/// loaded map.
template <int D = 2>
Fitness<D> fitness_from_array(const py::handle& array, double resolution, Vec<D> origin);

/// The same copy without the [0, 1] check: a map-tool layer (NaN = unknown) or an elevation
/// grid. `what` names the array in the FormatError for a wrong shape.
template <int D = 2>
Field<double, D> field_from_array(const py::handle& array, double resolution, Vec<D> origin,
                                  const char* what);

}  // namespace ghpf::python
