// SPDX-License-Identifier: Apache-2.0
// P as the Python functions take it: a ghpf.Map or a 2D array.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <utility>

#include "ghpf/grid/grid.hpp"

namespace ghpf::python {

namespace py = pybind11;

/// What solve/plan/evaluate_path were given as P: a ghpf.Map (used in place) or an array (one
/// copy, placed by `resolution` and `origin`, which a Map refuses: it places itself).
class FitnessArg {
 public:
  FitnessArg(const py::handle& p, std::optional<double> resolution,
             std::optional<std::pair<double, double>> origin);
  const FitnessMap& map() const { return map_ != nullptr ? *map_ : owned_; }

 private:
  const FitnessMap* map_ = nullptr;
  FitnessMap owned_;
};
}  // namespace ghpf::python
