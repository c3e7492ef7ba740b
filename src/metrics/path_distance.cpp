// SPDX-License-Identifier: Apache-2.0
#include "ghpf/metrics/path_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ghpf {

namespace {

// Distance from p to the segment a-b.
template <int D>
double to_segment(const Vec<D>& p, const Vec<D>& a, const Vec<D>& b) {
  double dd = 0.0;
  double t = 0.0;
  for (int axis = 0; axis < D; ++axis) {
    const double d = b[axis] - a[axis];
    dd += d * d;
    t += (p[axis] - a[axis]) * d;
  }
  t = dd > 0.0 ? std::clamp(t / dd, 0.0, 1.0) : 0.0;
  double s = 0.0;
  for (int axis = 0; axis < D; ++axis) {
    const double q = a[axis] + t * (b[axis] - a[axis]) - p[axis];
    s += q * q;
  }
  return std::sqrt(s);
}

// The largest distance from a vertex of a to the polyline b (b not empty).
template <int D>
double one_sided(std::span<const Vec<D>> a, std::span<const Vec<D>> b) {
  double worst = 0.0;
  for (const Vec<D>& p : a) {
    double best =
        b.size() == 1 ? to_segment<D>(p, b[0], b[0]) : std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < b.size(); ++k) {
      best = std::min(best, to_segment<D>(p, b[k], b[k + 1]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

template <int D>
double hausdorff_distance(std::span<const std::type_identity_t<Vec<D>>> a,
                          std::span<const std::type_identity_t<Vec<D>>> b) {
  if (a.empty() || b.empty()) {
    return a.empty() && b.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  }
  return std::max(one_sided<D>(a, b), one_sided<D>(b, a));
}

template double hausdorff_distance<2>(std::span<const Vec<2>>, std::span<const Vec<2>>);
template double hausdorff_distance<3>(std::span<const Vec<3>>, std::span<const Vec<3>>);

}  // namespace ghpf
