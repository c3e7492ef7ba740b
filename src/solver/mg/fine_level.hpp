// SPDX-License-Identifier: Apache-2.0
// The finest level of the aggregation multigrid, kept structured (internal header): face
// conductances and inverse diagonal in single precision on the grid itself, no index arrays
// and no copy of the matrix; red-black Gauss-Seidel on both cores.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "ghpf/solver/stencil.hpp"
#include "solver/mg/levels.hpp"

namespace ghpf::detail::mg {

class FineLevel {
 public:
  /// Aggregates the unknowns of s (setup); s itself is not kept.
  explicit FineLevel(const StencilSystem& s);

  std::size_t aggregate_count() const { return aggregates_; }
  /// Cells of the grid (unknowns or not).
  std::size_t cells() const { return layer_ * static_cast<std::size_t>(nz_); }
  /// Level 1: the Galerkin operator on the aggregates (built from s in double precision).
  Level coarse_level(const StencilSystem& s) const;

  // One application of the finest level's part of the cycle for z = B r, in single precision
  // on the level's own x, b = float(r) read from r as it goes (mixed precision: the outer CG in
  // double sees only r and z; r must stay unchanged until postsmooth):
  // presmooth(r), restrict_residual(rc), the coarse correction e, prolong_add(e),
  // postsmooth(z).

  /// b = float(r); x = forward red-black Gauss-Seidel from x = 0 for A x = b (red, then black).
  /// Keeps a pointer to r for the calls up to postsmooth.
  void presmooth(std::span<const double> r);
  /// rc = P^T (b - A x) (rc has aggregate_count() entries).
  void restrict_residual(std::span<float> rc);
  /// x += P e.
  void prolong_add(std::span<const float> e);
  /// Backward red-black Gauss-Seidel (black, then red): the adjoint of presmooth; z = x
  /// (the last half-sweep writes z).
  void postsmooth(std::span<double> z);

 private:
  // One row (j, k) of the 5/7-point stencil: x and the faces of the row and of its neighbour
  // rows; a missing neighbour row is this row's x seen through zero faces.
  struct RowStencil {
    const float *x, *e, *xs, *gs, *xn, *gn, *xd, *gd, *xu, *gu;
    // sum g_n x_n over the neighbours of cell i of the row, in the order west, east, south,
    // north, down, up (kWest/kEast: whether the row has cell i - 1 / i + 1).
    template <bool kWest, bool kEast>
    float sum(int i) const {
      float s = 0.0f;
      if constexpr (kWest) s += e[i - 1] * x[i - 1];
      if constexpr (kEast) s += e[i] * x[i + 1];
      return s + gs[i] * xs[i] + gn[i] * xn[i] + gd[i] * xd[i] + gu[i] * xu[i];
    }
    // sum g_n (x_n - x_i), the same order.
    template <bool kWest, bool kEast>
    float flux(int i) const {
      const float xi = x[i];
      float s = 0.0f;
      if constexpr (kWest) s += e[i - 1] * (x[i - 1] - xi);
      if constexpr (kEast) s += e[i] * (x[i + 1] - xi);
      return s + gs[i] * (xs[i] - xi) + gn[i] * (xn[i] - xi) + gd[i] * (xd[i] - xi) +
             gu[i] * (xu[i] - xi);
    }
  };
  RowStencil row_stencil(std::span<const float> x, int j, int k) const;
  // One sweep of x over the cells of one colour ((i + j + k) % 2).
  void sweep(int colour);
  // sum over the neighbours n of c of g_cn x_n.
  template <class V>
  float neighbour_sum(std::size_t c, int i, int j, int k, const V& x) const;

  int nx_ = 0, ny_ = 0, nz_ = 1;
  std::size_t layer_ = 0;
  LargeVector<float> east_, north_, up_, inv_diag_;  // inv_diag_ = 0 off the unknowns
  LargeVector<Index> aggregate_;                     // kNoAggregate: eliminated or not an unknown
  LargeVector<float> x_;                             // the cycle's iterate
  const double* b_ = nullptr;                        // its right-hand side: the r of presmooth
  std::vector<float> zeros_;                         // nx zero faces (missing neighbour rows)
  std::vector<Index> eliminated_;                    // cells without an aggregate, unknowns
  std::vector<float> r_;                             // residual at the eliminated cells
  std::vector<std::pair<Index, float>> extra_;       // the nonzero diag_extra (Dirichlet)
  // Aggregates that span two rows of 2 x 2 blocks (a lone cell joined across the block border):
  // their cells are added to rc serially, in cell order, after the parallel rows, so no two
  // threads add into one coarse entry and the sum's order never depends on the threads.
  std::vector<std::uint8_t> crosses_;  // per aggregate
  std::vector<Index> crossing_;        // the cells of those aggregates, in cell order
  std::size_t aggregates_ = 0;
};

}  // namespace ghpf::detail::mg
