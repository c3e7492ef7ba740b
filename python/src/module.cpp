// SPDX-License-Identifier: Apache-2.0
// `import ghpf`: gamma-harmonic potential field planning on NumPy arrays (README.md, ghpf.pyi).
#include <pybind11/pybind11.h>

#include "bindings.hpp"

#ifndef GHPF_VERSION
#error "GHPF_VERSION must come from project(VERSION) in CMake"
#endif

PYBIND11_MODULE(ghpf, m) {
  m.doc() =
      "Motion planning with gamma-harmonic potential fields: solve div(P grad V) = 0 with "
      "V(start) = 1, V(goal) = 0 on a fitness map P in [0, 1], follow u = -grad V. World "
      "coordinates are metres (x east, y north, origin at the lower-left corner of cell (0, 0)); "
      "arrays are indexed [row j, column i] with row 0 the SOUTH edge.";
  m.attr("__version__") = GHPF_VERSION;
  ghpf::python::bind_errors(m);
  ghpf::python::bind_maps(m);
  ghpf::python::bind_metrics(m);
  ghpf::python::bind_results(m);
  ghpf::python::bind_solve(m);
  ghpf::python::bind_planner(m);
  ghpf::python::bind_drift(m);
  ghpf::python::bind_volume(m);
  ghpf::python::bind_baselines(m);
  ghpf::python::bind_simulate(m);
  ghpf::python::bind_maptools(m);
  ghpf::python::bind_render(m);
}
