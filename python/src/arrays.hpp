// SPDX-License-Identifier: Apache-2.0
// NumPy arrays over ghpf's own storage (no copies) and the one copy from a NumPy P into a map.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::python {

namespace py = pybind11;

/// An (ny, nx) array over a field's values; `owner` (the Python object holding the field) is
/// kept alive by the array. Read-only unless `writable`.
template <class T>
py::array field_view(Field<T>& field, py::handle owner, bool writable);

/// A read-only (N, 2) float64 array over world points; `owner` holds them.
py::array points_view(const std::vector<Vec2>& points, py::handle owner);

/// An (ny, nx, 2) float64 array over a vector field ([..., 0] = x component); `owner` holds it.
py::array vec2_field_view(Field<Vec2>& field, py::handle owner, bool writable);

/// A writable (ny, nx, 2) float64 array that takes over a vector field.
py::array take_vec2_field(Field<Vec2>&& field);

/// A writable (ny, nx) array that takes over a scalar field (no copy).
template <class T>
py::array take_field(Field<T>&& field);

/// A read-only (N, 2) int32 array of (i, j) over cell indices; `owner` holds them.
py::array cells_view(const std::vector<CellIndex>& cells, py::handle owner);

/// Points from an (N, 2) array-like of world metres (a copy: paths are small).
std::vector<Vec2> points_from(const py::handle& array, const char* what);

/// A world point from a 2-sequence (x, y) in metres.
Vec2 point_from(const py::handle& object, const char* what);

/// P from a 2D array-like, indexed [j, i] with row 0 the south edge: copied once into ghpf's
/// storage, converting any numeric dtype and layout on the way (numpy.copyto). Checked for
/// values in [0, 1] (Error kInvalidMap) like a loaded map.
FitnessMap fitness_from_array(const py::handle& array, double resolution, Vec2 origin);

/// The same copy without the [0, 1] check: a map-tool layer (NaN = unknown) or an elevation
/// grid. `what` names the array in the FormatError for a wrong shape.
Field<double> field_from_array(const py::handle& array, double resolution, Vec2 origin,
                               const char* what);

}  // namespace ghpf::python
