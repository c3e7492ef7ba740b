// SPDX-License-Identifier: Apache-2.0
// The coarse levels of the aggregation multigrid (internal header): CSR operators in single
// precision, aggregation by both-sided strength inside geometric blocks, elimination of weak
// nodes, Galerkin coarsening, Gauss-Seidel, and the dense solve of the coarsest level.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/large_page_allocator.hpp"

namespace ghpf::detail::mg {

using Index = std::uint32_t;
/// aggregate[] of a node that has no coarse node: eliminated (interpolated from its neighbours)
/// or not an unknown.
constexpr Index kNoAggregate = static_cast<Index>(-1);

constexpr double kStrength = 0.25;  ///< both-sided strength of connection
/// A node whose every coupling is below this fraction of the neighbour's strongest coupling is
/// eliminated instead of aggregated (a P = 1e-6 cell among free ones, a sealed pocket).
constexpr double kWeak = 0.01;

/// The nodes of each aggregate of a level (see group_members in mg_galerkin.hpp).
struct Members {
  LargeVector<Index> start;
  LargeVector<Index> list;
};

/// One level: off-diagonal couplings in CSR (values are the negative conductances) and each
/// row's sum `extra` (its coupling to eliminated Dirichlet data, >= 0). The diagonal is
/// extra + the couplings, summed from positive terms so that a tiny extra survives rounding.
struct Level {
  std::size_t n = 0;
  LargeVector<std::uint32_t> row{0};
  LargeVector<Index> col;
  LargeVector<float> val;
  LargeVector<float> extra;
  LargeVector<float> diag, inv_diag;     ///< diag is freed once the hierarchy is built
  LargeVector<std::uint32_t> lower_end;  ///< row i's columns below i are [row[i], lower_end[i])
  LargeVector<std::int32_t> bx, by, bz;  ///< geometric block of each node (setup only)
  LargeVector<Index> aggregate;          ///< node -> node of the next level, or kNoAggregate
  Members members;                       ///< the inverse of aggregate (set by index_members)
  LargeVector<Index> eliminated;         ///< nodes without an aggregate
  /// rhs/sol hold this level's coarse problem; the rest is K-cycle scratch.
  LargeVector<float> rhs, sol, r, c1, v1, c2, v2, rt;
  LargeVector<float> frozen;               ///< x before a threaded Gauss-Seidel sweep
  std::vector<std::vector<Index>> border;  ///< per thread: rows coupled across its row block
  LargeVector<std::uint8_t> crosses;       ///< blocked levels: row coupled to another row block
  LargeVector<Index> frozen_rows;          ///< blocked levels: rows another row block reads

  /// Drops the couplings negligible to both their rows, sets diag and inv_diag from the rest
  /// and extra, and sizes the vectors.
  void prepare();
};

/// Groups the nodes of `l` into aggregates (fills l.aggregate); returns the aggregate count.
/// `similar_scale` additionally joins coupled nodes of diagonals within a factor 10 (used only
/// where strength alone leaves a level that barely shrinks).
std::size_t aggregate(Level& l, bool similar_scale);

/// Pairwise aggregation of `l` without blocks (fills l.aggregate); returns the aggregate count.
std::size_t pair(Level& l);

/// The Galerkin operator P^T A P of the next level: piecewise-constant on aggregates, and the
/// exact elimination (Schur complement) of every node without an aggregate. Sets f.members.
Level coarsen(Level& f, std::size_t nc);

/// Sets l.members and l.eliminated from l.aggregate (nc aggregates), for restrict_to; coarsen
/// does it too, so only an aggregation changed after coarsening needs it again.
void index_members(Level& l, std::size_t nc);

/// y = A x.
void multiply(const Level& l, std::span<const float> x, std::span<float> y);

/// y = A x, and returns {x.y, x.u, x.w} (x.w = 0 if w is empty) from the same pass.
std::array<double, 3> multiply_dot(const Level& l, std::span<const float> x, std::span<float> y,
                                   std::span<const float> u, std::span<const float> w);

/// x = one forward Gauss-Seidel sweep from x = 0 for A x = b (hybrid across threads on large
/// levels), and r = b - A x, in one pass over the matrix.
void smooth_from_zero(Level& l, std::span<const float> b, std::span<float> x, std::span<float> r);

/// One Gauss-Seidel sweep for A x = b, forward or backward (hybrid across threads on large
/// levels: Jacobi between the threads' row blocks).
void gauss_seidel(Level& l, std::span<const float> b, std::span<float> x, bool forward);

/// rc = P^T r: r of each node to its aggregate; an eliminated node's share to its neighbours'.
void restrict_to(const Level& f, std::span<const float> r, std::span<float> rc);

/// x += P e.
void prolong_add(const Level& f, std::span<const float> e, std::span<float> x);

/// Dense Cholesky factor of a small level (the coarsest).
class DenseCholesky {
 public:
  void factor(const Level& a);
  void solve(std::span<const float> b, std::span<float> x) const;

 private:
  std::size_t m_ = 0;
  std::vector<double> packed_;     // its lower triangle, row k at k (k + 1) / 2
  mutable std::vector<double> y_;  // solve's scratch
};

}  // namespace ghpf::detail::mg
