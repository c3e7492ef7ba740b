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

}  // namespace

std::vector<DriftSample> drift_profile(const DriftField& drift, std::span<const Vec2> path) {
  std::vector<DriftSample> out;
  double s = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 d = path[k] - path[k - 1];
    const double length = norm(d);
    if (!(length > 0.0)) continue;
    DriftSample sample;
    sample.position = 0.5 * (path[k] + path[k - 1]);
    sample.s = s + 0.5 * length;
    sample.length = length;
    sample.heading = std::atan2(d.y, d.x);
    sample.drift = drift_at(drift, sample.position);
    sample.drift_speed = norm(sample.drift);
    if (sample.drift_speed > 0.0) {
      sample.drift_angle = std::atan2(sample.drift.y, sample.drift.x);
      sample.difference = wrap_angle(sample.heading - sample.drift_angle);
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
  DriftPathMetrics m;
  double harvesting = 0.0;
  double with_drift = 0.0;
  double abs_difference = 0.0;
  for (const DriftSample& p : profile) {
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

double ground_speed(Vec2 t, Vec2 c, double s) {
  const double along = dot(t, c);
  const double cross_sq = dot(c, c) - along * along;
  const double disc = s * s - cross_sq;
  if (disc < 0.0) return kNaN;
  const double g = along + std::sqrt(disc);
  return g > 0.0 ? g : kNaN;
}

TraverseCost traverse(std::span<const DriftSample> profile, const VehicleModel& vehicle) {
  TraverseCost cost;
  double length = 0.0;
  for (const DriftSample& p : profile) {
    length += p.length;
    const Vec2 t{std::cos(p.heading), std::sin(p.heading)};
    const double g = ground_speed(t, p.drift, vehicle.speed);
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

}  // namespace ghpf
