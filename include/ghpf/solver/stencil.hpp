// SPDX-License-Identifier: Apache-2.0
// The symmetric 5-point (2D) / 7-point (3D) system that every GHPF solver takes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace ghpf {

/// A symmetric positive (semi)definite 5-point (nz == 1) or 7-point (nz > 1) system on an
/// nx x ny x nz grid, cell c = (k * ny + j) * nx + i:
///   (A x)_c = (sum of the face conductances of c + diag_extra_c) x_c - sum_n g_cn x_n.
/// `east[c]` couples c = (i, j, k) with (i+1, j, k), `north[c]` with (i, j+1, k), `up[c]` with
/// (i, j, k+1); each is 0 on the last column/row/layer and at every face that touches a cell
/// that is not an unknown. `up` may be empty when nz == 1.
/// `diag_extra` carries couplings to eliminated Dirichlet cells. Cells with `unknown[c] == 0` are
/// not part of the system: solvers leave x there untouched.
struct StencilSystem {
  int nx = 0;
  int ny = 0;
  int nz = 1;
  std::vector<double> east;
  std::vector<double> north;
  std::vector<double> up;
  std::vector<double> diag_extra;
  std::vector<std::uint8_t> unknown;

  std::size_t size() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
           static_cast<std::size_t>(nz);
  }
  /// Cells per layer (nx * ny): the stride of `up`.
  std::size_t layer() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  /// Whether the `up` couplings take part (nz > 1 and `up` given).
  bool has_up() const { return nz > 1 && !up.empty(); }
  /// Diagonal entry of row c.
  double diagonal(std::size_t c) const;
};

/// y = A x over the unknowns (y at other cells is set to 0).
void apply(const StencilSystem& a, std::span<const double> x, std::span<double> y);

/// r = b - A x over the unknowns (r at other cells is set to 0).
void residual(const StencilSystem& a, std::span<const double> b, std::span<const double> x,
              std::span<double> r);

/// Euclidean norm over the unknowns.
double norm_unknowns(const StencilSystem& a, std::span<const double> v);

}  // namespace ghpf
