// SPDX-License-Identifier: Apache-2.0
#include "ghpf/path/policy.hpp"

#include <cmath>
#include <optional>

namespace ghpf {

template <int D>
Policy<D>::Policy(const BasicPotential<D>& potential)
    : geometry_(potential.v.geometry()), potential_(&potential) {}

template <int D>
double Policy<D>::face(int axis, const Index<D>& c) const {
  Index<D> d = c;
  d[axis] += 1;
  if (!admissible(c) || !admissible(d)) return 0.0;  // a wall or the edge: zero flux
  return -(potential_->v[d] - potential_->v[c]);
}

// The normal component along `axis` on the cell's face at coordinate f of that axis, blended
// with the faces beside it in the tangential axes towards the point (t: its position inside the
// cell, [0, 1] per axis); a closed neighbour face mirrors the own value (slip along the wall).
template <int D>
double Policy<D>::normal_at(int axis, const Index<D>& cell, int f, const Vec<D>& t) const {
  Index<D> below = cell;
  below[axis] = f - 1;
  Index<D> above = below;
  above[axis] = f;
  if (!admissible(below) || !admissible(above)) return 0.0;
  const double own = face(axis, below);
  // The face shifted by `shift` cells in the tangential axes, or nullopt where it is closed.
  auto shifted = [&](const Index<D>& shift) -> std::optional<double> {
    Index<D> lo = below;
    for (int a = 0; a < D; ++a) lo[a] += shift[a];
    Index<D> hi = lo;
    hi[axis] = f;
    if (!admissible(lo) || !admissible(hi)) return std::nullopt;
    return face(axis, lo);
  };
  int tangential[D - 1];
  for (int a = 0, n = 0; a < D; ++a) {
    if (a != axis) tangential[n++] = a;
  }
  double w[D - 1];
  Index<D> step[D - 1];
  for (int n = 0; n < D - 1; ++n) {
    const int a = tangential[n];
    w[n] = std::abs(t[a] - 0.5);
    step[n] = Index<D>{};
    step[n][a] = t[a] >= 0.5 ? 1 : -1;
  }
  if constexpr (D == 2) {
    // Linear across the one neighbouring face row.
    const std::optional<double> side = shifted(step[0]);
    return side ? (1.0 - w[0]) * own + w[0] * *side : own;
  } else {
    // Bilinear across the three neighbouring faces; the diagonal one, if closed, is the mean of
    // the two beside it.
    Index<D> both = step[0];
    for (int a = 0; a < D; ++a) both[a] += step[1][a];
    const double vb = shifted(step[0]).value_or(own);
    const double vc = shifted(step[1]).value_or(own);
    const double vbc = shifted(both).value_or(0.5 * (vb + vc));
    const double wb = w[0];
    const double wc = w[1];
    return (1.0 - wb) * (1.0 - wc) * own + wb * (1.0 - wc) * vb + (1.0 - wb) * wc * vc +
           wb * wc * vbc;
  }
}

template <int D>
Vec<D> Policy<D>::at_grid(const Vec<D>& g) const {
  const std::optional<Index<D>> cell = geometry_.cell_at_grid(g);
  if (!cell || !admissible(*cell)) return {};
  Vec<D> t{};  // position inside the cell, [0, 1] per axis
  for (int axis = 0; axis < D; ++axis) t[axis] = g[axis] - (*cell)[axis];
  Vec<D> u{};
  for (int axis = 0; axis < D; ++axis) {
    const int f = (*cell)[axis];
    u[axis] =
        (1.0 - t[axis]) * normal_at(axis, *cell, f, t) + t[axis] * normal_at(axis, *cell, f + 1, t);
  }
  return u;
}

template <int D>
Vec<D> Policy<D>::at_cell_centre(const Index<D>& c) const {
  if (!admissible(c)) return {};
  const double inv_h = 1.0 / geometry_.resolution;
  Vec<D> u{};
  for (int axis = 0; axis < D; ++axis) {
    Index<D> below = c;
    below[axis] -= 1;
    u[axis] = 0.5 * (face(axis, below) + face(axis, c)) * inv_h;
  }
  return u;
}

template <int D>
Field<Vec<D>, D> Policy<D>::at_cell_centres() const {
  Field<Vec<D>, D> u(geometry_, Vec<D>{});
  for (std::size_t c = 0; c < u.size(); ++c) {
    u.storage()[c] = at_cell_centre(geometry_.cell_of_index(c));
  }
  return u;
}

template class Policy<2>;
template class Policy<3>;

}  // namespace ghpf
