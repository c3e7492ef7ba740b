// SPDX-License-Identifier: Apache-2.0
// Helpers of the tests written once for maps (D = 2) and volumes (D = 3): the typed-test list
// and cubes, corner cells and diagonal points of either dimension.
#pragma once

#include <gtest/gtest.h>

#include <type_traits>

#include "ghpf/grid/grid.hpp"

namespace ghpf::testing {

/// TYPED_TEST_SUITE(Suite, BothDimensions): TypeParam::value is D.
using BothDimensions =
    ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;

/// n cells along every axis, origin 0.
template <int D>
Geometry<D> cube(int n, double resolution = 1.0) {
  Geometry<D> g{};
  g.nx = g.ny = n;
  if constexpr (D == 3) g.nz = n;
  g.resolution = resolution;
  return g;
}

/// The cell (value, value[, value]).
template <int D>
Index<D> corner(int value) {
  Index<D> c{};
  for (int axis = 0; axis < D; ++axis) c[axis] = value;
  return c;
}

/// The point (value, value[, value]).
template <int D>
Vec<D> point(double value) {
  Vec<D> p{};
  for (int axis = 0; axis < D; ++axis) p[axis] = value;
  return p;
}

/// The point (x, y) on a map, (x, y, z) in a volume.
template <int D>
Vec<D> at(double x, double y, double z = 0.0) {
  Vec<D> v{};
  v.x = x;
  v.y = y;
  if constexpr (D == 3) v.z = z;
  return v;
}

}  // namespace ghpf::testing
