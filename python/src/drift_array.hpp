// SPDX-License-Identifier: Apache-2.0
// A drift field from a NumPy array (plan_drift's and simulate's `drift=`), on a map or a volume.
#pragma once

#include <pybind11/pybind11.h>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf::python {

/// Psi from an (ny, nx, 2) array of (east, north) m/s on the map `g`, or an (nz, ny, nx, 3) array
/// of (east, north, up) m/s on the volume `g`: one copy, like P. Error(kUsage) for another shape;
/// validate_drift's errors for non-finite values. Instantiated for 2 and 3 (drift.cpp).
template <int D>
BasicDriftField<D> drift_from_array(const pybind11::handle& array, const Geometry<D>& g);

}  // namespace ghpf::python
