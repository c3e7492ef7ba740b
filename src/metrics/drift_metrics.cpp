// SPDX-License-Identifier: Apache-2.0
#include "ghpf/metrics/drift_metrics.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace ghpf {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

// Theta between the segment direction d and Psi: on a map the signed heading difference of
// Fig. 22, in a volume the angle in space (atan2 of |d x Psi| and d.Psi, accurate near 0 and pi).
template <int D>
double heading_difference(const BasicDriftSample<D>& sample, const Vec<D>& d) {
  if constexpr (D == 2) {
    return wrap_angle(sample.heading - sample.drift_angle);
  } else {
    return std::atan2(norm(cross(d, sample.drift)), dot(d, sample.drift));
  }
}

template <int D>
DriftPathMetrics evaluate_profile(std::span<const BasicDriftSample<D>> profile) {
  DriftPathMetrics m;
  double harvesting = 0.0;
  double with_drift = 0.0;
  double abs_difference = 0.0;
  for (const BasicDriftSample<D>& p : profile) {
    m.length += p.length;
    // Where |Psi| = 0 the angle is undefined: cos Theta = 0, Fc = K/2 (eq. 14).
    const double cos_theta = std::isnan(p.difference) ? 0.0 : std::cos(p.difference);
    m.cost_u += 0.5 * (1.0 - cos_theta) * p.length;
    if (std::isnan(p.difference)) continue;
    with_drift += p.length;
    abs_difference += std::fabs(p.difference) * p.length;
    if (std::fabs(p.difference) < 0.5 * std::numbers::pi) harvesting += p.length;
  }
  if (m.length > 0.0) m.harvesting_fraction = harvesting / m.length;
  m.mean_abs_difference = with_drift > 0.0 ? abs_difference / with_drift : kNaN;
  return m;
}

template <int D>
TraverseCost traverse_profile(std::span<const BasicDriftSample<D>> profile,
                              const VehicleModel& vehicle) {
  TraverseCost cost;
  double length = 0.0;
  for (const BasicDriftSample<D>& p : profile) {
    length += p.length;
    const double g = ground_speed(p.direction, p.drift, vehicle.speed);
    if (std::isnan(g)) {
      cost.feasible = false;
      cost.infeasible_length += p.length;
      continue;
    }
    cost.time_s += p.length / g;
  }
  cost.still_time_s = vehicle.speed > 0.0 ? length / vehicle.speed : kNaN;
  if (!cost.feasible) cost.time_s = std::numeric_limits<double>::infinity();
  cost.energy_j = vehicle.drag * vehicle.speed * vehicle.speed * vehicle.speed * cost.time_s;
  return cost;
}

}  // namespace

template <int D>
std::vector<BasicDriftSample<D>> drift_profile(const BasicDriftField<D>& drift,
                                               std::span<const std::type_identity_t<Vec<D>>> path) {
  std::vector<BasicDriftSample<D>> out;
  double s = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec<D> d = path[k] - path[k - 1];
    const double length = norm(d);
    if (!(length > 0.0)) continue;
    BasicDriftSample<D> sample;
    sample.position = 0.5 * (path[k] + path[k - 1]);
    sample.s = s + 0.5 * length;
    sample.length = length;
    sample.heading = std::atan2(d.y, d.x);
    // On a map the direction of the heading itself, as traverse always took it.
    if constexpr (D == 2) {
      sample.direction = {std::cos(sample.heading), std::sin(sample.heading)};
    } else {
      sample.direction = (1.0 / length) * d;
    }
    sample.drift = drift_at(drift, sample.position);
    sample.drift_speed = norm(sample.drift);
    if (sample.drift_speed > 0.0) {
      sample.drift_angle = std::atan2(sample.drift.y, sample.drift.x);
      sample.difference = heading_difference(sample, d);
    } else {
      sample.drift_angle = kNaN;
      sample.difference = kNaN;
    }
    out.push_back(sample);
    s += length;
  }
  return out;
}

DriftPathMetrics evaluate_drift(std::span<const DriftSample> profile) {
  return evaluate_profile(profile);
}
DriftPathMetrics evaluate_drift(std::span<const VolumeDriftSample> profile) {
  return evaluate_profile(profile);
}

template <int D>
double ground_speed(const Vec<D>& t, const std::type_identity_t<Vec<D>>& c, double s) {
  const double along = dot(t, c);
  const double cross_sq = dot(c, c) - along * along;
  const double disc = s * s - cross_sq;
  if (disc < 0.0) return kNaN;
  const double g = along + std::sqrt(disc);
  return g > 0.0 ? g : kNaN;
}

TraverseCost traverse(std::span<const DriftSample> profile, const VehicleModel& vehicle) {
  return traverse_profile(profile, vehicle);
}
TraverseCost traverse(std::span<const VolumeDriftSample> profile, const VehicleModel& vehicle) {
  return traverse_profile(profile, vehicle);
}

#define GHPF_INSTANTIATE_DRIFT_METRICS(D)                                               \
  template std::vector<BasicDriftSample<D>> drift_profile<D>(const BasicDriftField<D>&, \
                                                             std::span<const Vec<D>>);  \
  template double ground_speed<D>(const Vec<D>&, const Vec<D>&, double);
GHPF_INSTANTIATE_DRIFT_METRICS(2)
GHPF_INSTANTIATE_DRIFT_METRICS(3)
#undef GHPF_INSTANTIATE_DRIFT_METRICS

}  // namespace ghpf
