// SPDX-License-Identifier: Apache-2.0
// The dispatch on P's dimension that the drift and simulate functions share: a ghpf.Map or an
// (ny, nx) array plans on a map, a ghpf.Volume or an (nz, ny, nx) array in a volume.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <type_traits>

#include "ghpf/io/volume_loader.hpp"
#include "maps.hpp"

namespace ghpf::python {

namespace py = pybind11;

/// Whether P is a volume: a ghpf.Volume, or an array-like of three dimensions.
inline bool is_volume(const py::handle& p) {
  if (py::isinstance<io::LoadedVolume>(p)) return true;
  return py::module_::import("numpy").attr("ndim")(p).cast<int>() == 3;
}

/// Calls f with P as a map (FitnessMap) or a volume (FitnessVolume), by P's dimension, read as
/// solve and solve_volume read it (BasicFitnessArg); `origin` is (x, y) or (x, y, z)
/// accordingly.
template <class F>
py::object on_fitness(const py::handle& p, const std::optional<double>& resolution,
                      const py::object& origin, F&& f) {
  auto with = [&](auto dimension) {
    constexpr int D = decltype(dimension)::value;
    std::optional<Coordinates<D>> place;
    if (!origin.is_none()) place = origin.cast<Coordinates<D>>();
    const BasicFitnessArg<D> grid(p, resolution, place);
    return f(grid.map());
  };
  if (is_volume(p)) return with(std::integral_constant<int, 3>{});
  return with(std::integral_constant<int, 2>{});
}

}  // namespace ghpf::python
