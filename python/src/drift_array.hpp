// SPDX-License-Identifier: Apache-2.0
// A drift field from a NumPy array (plan_drift's and simulate's `drift=`).
#pragma once

#include <pybind11/pybind11.h>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf::python {

/// Psi from an (ny, nx, 2) array of (east, north) m/s on the grid `g`: one copy, like P.
/// Error(kUsage) for another shape; validate_drift's errors for non-finite values.
DriftField drift_from_array(const pybind11::handle& array, const GridGeometry& g);

}  // namespace ghpf::python
