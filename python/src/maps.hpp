// SPDX-License-Identifier: Apache-2.0
// P as the Python functions take it: a ghpf.Map or a 2D array, a ghpf.Volume or a 3D array; and
// the Python form of a grid's placement.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>

#include "ghpf/grid/grid.hpp"
#include "ghpf/io/map_loader.hpp"
#include "ghpf/io/volume_loader.hpp"

namespace ghpf::python {

namespace py = pybind11;

/// A loaded grid as Python holds it: ghpf.Map (io::LoadedMap) or ghpf.Volume (io::LoadedVolume).
template <int D>
using Loaded = std::conditional_t<D == 2, io::LoadedMap, io::LoadedVolume>;

/// A point, an origin or a cell as Python passes it: (x, y) or (x, y, z) metres, (i, j) or
/// (i, j, k).
template <int D, class T>
using PyTuple = std::conditional_t<D == 2, std::pair<T, T>, std::tuple<T, T, T>>;
template <int D>
using Coordinates = PyTuple<D, double>;
template <int D>
using CellTuple = PyTuple<D, int>;

/// The Vec<D> or Index<D> of such a tuple.
template <class V, class Tuple>
V from_tuple(const Tuple& t) {
  V v;
  v[0] = std::get<0>(t);
  v[1] = std::get<1>(t);
  if constexpr (V::dim == 3) v[2] = std::get<2>(t);
  return v;
}
template <int D>
Vec<D> vec_of(const Coordinates<D>& t) {
  return from_tuple<Vec<D>>(t);
}

/// What solve/plan/evaluate_path (and their volume forms) were given as P: a ghpf.Map or
/// ghpf.Volume (used in place) or an array (one copy, placed by `resolution` and `origin`, which
/// a Map or Volume refuses: it places itself).
template <int D>
class BasicFitnessArg {
 public:
  BasicFitnessArg(const py::handle& p, std::optional<double> resolution,
                  std::optional<Coordinates<D>> origin);
  const Fitness<D>& map() const { return map_ != nullptr ? *map_ : owned_; }

 private:
  const Fitness<D>* map_ = nullptr;
  Fitness<D> owned_;
};
using FitnessArg = BasicFitnessArg<2>;
using VolumeArg = BasicFitnessArg<3>;

/// What the grid classes' shared members say, per dimension.
struct GridClassDocs {
  const char* name;  ///< "Map" / "Volume"
  const char* doc;
  const char* init;
  const char* p;
  const char* kind;
  const char* resolution;
  const char* origin;
  const char* shape;
};

/// ghpf.Map or ghpf.Volume with the members they share: the array constructor, p, kind,
/// resolution, origin, shape. The caller adds the rest.
template <int D>
py::class_<Loaded<D>> bind_grid_class(py::module_& m, const GridClassDocs& docs);

}  // namespace ghpf::python
