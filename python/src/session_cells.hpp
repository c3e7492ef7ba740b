// SPDX-License-Identifier: Apache-2.0
// The update_cells of ghpf.Planner and ghpf.VolumePlanner: an (N, D) integer array of cells and
// N values, checked here for shape and by the session for sense.
#pragma once

#include <pybind11/numpy.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/plan/planner_session.hpp"

namespace ghpf::python {

template <int D>
void update_session_cells(BasicPlanner<D>& session, const pybind11::handle& cells,
                          const pybind11::handle& values) {
  namespace py = pybind11;
  const auto c = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(cells);
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!c || c.ndim() != 2 || c.shape(1) != D) {
    throw Error(ErrorCode::kUsage, std::string("update_cells: cells must be an (N, ") +
                                       (D == 2 ? "2) array of (i, j)" : "3) array of (i, j, k)"));
  }
  if (!v || v.ndim() != 1) {
    throw Error(ErrorCode::kUsage, "update_cells: values must be a 1-D array of P");
  }
  // Beyond int, a cell is outside every grid: clamped to one the session refuses by name.
  auto narrow = [](long long x) {
    return static_cast<int>(std::clamp<long long>(x, -1, std::numeric_limits<int>::max()));
  };
  std::vector<Index<D>> at(static_cast<std::size_t>(c.shape(0)));
  for (std::size_t k = 0; k < at.size(); ++k) {
    for (int axis = 0; axis < D; ++axis) {
      at[k][axis] = narrow(c.at(static_cast<py::ssize_t>(k), axis));
    }
  }
  session.update_cells(at, std::vector<double>(v.data(), v.data() + v.size()));
}

}  // namespace ghpf::python
