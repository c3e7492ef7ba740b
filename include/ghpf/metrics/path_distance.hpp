// SPDX-License-Identifier: Apache-2.0
// How far apart two paths are: the measure by which a replanned or loosely solved path is
// compared with a reference path (planner sessions, solver tolerances).
#pragma once

#include <span>
#include <type_traits>

#include "ghpf/grid/grid.hpp"

namespace ghpf {

/// The Hausdorff distance between two polylines (same units as their points): the largest
/// distance from a vertex of either to the other polyline (point-to-segment, so two samplings of
/// one curve are close however their vertices fall). A one-point polyline is its point; an
/// empty one is infinitely far from any other (0 from another empty one). O(|a| |b|).
template <int D>
double hausdorff_distance(std::span<const std::type_identity_t<Vec<D>>> a,
                          std::span<const std::type_identity_t<Vec<D>>> b);

}  // namespace ghpf
