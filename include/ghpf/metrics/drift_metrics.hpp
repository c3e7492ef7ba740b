// SPDX-License-Identifier: Apache-2.0
// How well a path uses the drift: the heading-drift differential (Fig. 22, 25), the cost
// functional U of eq. (13)-(14), and the time and energy of a vehicle riding the current.
#pragma once

#include <span>
#include <type_traits>
#include <vector>

#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/drift_field.hpp"

namespace ghpf {

/// One path segment against the drift at its midpoint (Psi by drift_at), on a map or in a volume.
template <int D>
struct BasicDriftSample {
  double s = 0.0;     ///< arc length at the segment midpoint, metres
  Vec<D> position{};  ///< the midpoint, metres
  /// atan2 of the segment, radians (in a volume: of its horizontal part, the compass heading).
  double heading = 0.0;
  /// atan2 of Psi, radians (in a volume: of its horizontal part); NaN where |Psi| = 0.
  double drift_angle = 0.0;
  /// Theta of eq. (14): on a map heading - drift angle wrapped to (-pi, pi]; in a volume the
  /// angle between the segment and Psi in [0, pi] (a sign needs a plane). NaN where |Psi| = 0.
  double difference = 0.0;
  double drift_speed = 0.0;  ///< |Psi|, m/s
  Vec<D> drift{};            ///< Psi, m/s
  double length = 0.0;       ///< of the segment, metres
  Vec<D> direction{};        ///< the segment's unit direction
};
using DriftSample = BasicDriftSample<2>;
using VolumeDriftSample = BasicDriftSample<3>;

/// The differential of Fig. 22/25 along the path, one sample per segment of positive length.
template <int D>
std::vector<BasicDriftSample<D>> drift_profile(const BasicDriftField<D>& drift,
                                               std::span<const std::type_identity_t<Vec<D>>> path);

struct DriftPathMetrics {
  /// Length fraction of the path with |heading - drift angle| < pi/2: the energy-harvesting zone
  /// (the drift has a component along the motion). Segments with |Psi| = 0 are not in it.
  double harvesting_fraction = 0.0;
  /// Eq. (13) with Fc of eq. (14), K = 1: U = integral of (1 - cos Theta) / 2 ds, metres, since
  /// |grad V| dt = ds along x' = -grad V. Theta is the heading-drift angle; where |Psi| = 0,
  /// cos Theta = 0 (Fc = K/2). U / length is in [0, 1]: 0 all with the drift, 1 all against.
  double cost_u = 0.0;
  double mean_abs_difference = 0.0;  ///< length-weighted mean |difference| where |Psi| > 0, rad
  double length = 0.0;               ///< metres
};

/// The same measures in a volume, with Theta the angle in space (BasicDriftSample::difference).
DriftPathMetrics evaluate_drift(std::span<const DriftSample> profile);
DriftPathMetrics evaluate_drift(std::span<const VolumeDriftSample> profile);

/// A vehicle that moves at a constant own speed through the medium (water, air) and steers so
/// that its ground track follows the path (docs/drift.md). Power is drag * speed^3.
struct VehicleModel {
  double speed = 2.0;  ///< own speed through the medium, m/s
  double drag = 1.0;   ///< rho C_d A / 2, kg/m: power = drag * speed^3 W
};

struct TraverseCost {
  /// Seconds along the path; infinite if some segment cannot be held (cross current above the
  /// own speed, or a head current at least as fast).
  double time_s = 0.0;
  double energy_j = 0.0;           ///< drag * speed^3 * time_s, joules
  double still_time_s = 0.0;       ///< length / speed: the same path in still water
  double infeasible_length = 0.0;  ///< metres of the path the vehicle cannot hold
  bool feasible = true;
};

/// Ground speed along unit direction t in current c for own speed s: the positive root of
/// |g t - c| = s, g = t.c + sqrt(s^2 - |c x t|^2); NaN where no heading holds the track. The
/// same in 3D (|c x t|^2 = |c|^2 - (t.c)^2 for a unit t).
template <int D>
double ground_speed(const Vec<D>& t, const std::type_identity_t<Vec<D>>& c, double s);

/// Time and energy over the profile's segments, each at the current of its midpoint.
TraverseCost traverse(std::span<const DriftSample> profile, const VehicleModel& vehicle);
TraverseCost traverse(std::span<const VolumeDriftSample> profile, const VehicleModel& vehicle);

}  // namespace ghpf
