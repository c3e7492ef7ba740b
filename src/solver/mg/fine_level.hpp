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

  /// x = forward red-black Gauss-Seidel from x = 0 for A x = b (red, then black).
  void presmooth(std::span<const double> b, std::span<double> x) const;
  /// rc = P^T (b - A x) (rc has aggregate_count() entries).
  void restrict_residual(std::span<const double> b, std::span<const double> x, std::span<float> rc);
  /// x += P e.
  void prolong_add(std::span<const float> e, std::span<double> x) const;
  /// Backward red-black Gauss-Seidel (black, then red): the adjoint of presmooth.
  void postsmooth(std::span<const double> b, std::span<double> x) const;

 private:
  // One sweep over the cells of one colour ((i + j + k) % 2).
  void sweep(int colour, std::span<const double> b, std::span<double> x) const;
  // sum over the neighbours n of c of g_cn x_n.
  template <class V>
  double neighbour_sum(std::size_t c, int i, int j, int k, const V& x) const;

  int nx_ = 0, ny_ = 0, nz_ = 1;
  std::size_t layer_ = 0;
  LargeVector<float> east_, north_, up_, inv_diag_;  // inv_diag_ = 0 off the unknowns
  LargeVector<Index> aggregate_;                     // kNoAggregate: eliminated or not an unknown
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
