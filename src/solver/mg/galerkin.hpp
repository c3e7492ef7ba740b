// SPDX-License-Identifier: Apache-2.0
// Aggregation and Galerkin coarsening on any level (internal header). A level is seen through a
// small graph interface, so the structured finest level (no index arrays) and the CSR coarse
// levels share one implementation:
//   size(), active(i), extra(i) (row sum, >= 0), couplings(i, f) calling f(j, g) for every
//   active neighbour j with conductance g > 0, and block(i) (geometric block coordinates).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "solver/mg/levels.hpp"
#include "solver/parallel_threshold.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace ghpf::detail::mg {

/// Diagonal of row i: its row sum plus its couplings (positive terms only, no cancellation).
template <class G>
double graph_diagonal(const G& g, std::size_t i) {
  double d = g.extra(i);
  g.couplings(i, [&](std::size_t, double c) { d += c; });
  return d;
}

// Union-find with path halving.
struct DisjointSets {
  LargeVector<Index> parent;
  explicit DisjointSets(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), Index{0});
  }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

/// Aggregates of the active nodes of g (see mg_levels.hpp); returns their count.
/// Two nodes join when they lie in the same 2 x 2 (x 2) block of their level's blocks and the
/// coupling is at least kStrength of the strongest coupling of *both*: so an aggregate never
/// spans a wall, never merges two corridors, never averages a P = 1e-6 cell with free ones.
/// A node left alone that carries at least half of its coupling to neighbours for which that
/// coupling is weak (and none of whose neighbours is eliminated: an independent set) is
/// eliminated: its value follows those stiffer neighbours; it has no coarse node, its
/// correction is interpolated from its neighbours (classical AMG for that one node) and the
/// coarse operator is its exact Schur complement. Keeping such nodes as singletons stalled the
/// coarsening (docs/solver.md).
template <class G>
std::size_t aggregate_nodes(const G& g, bool similar_scale, LargeVector<Index>& agg) {
  const std::size_t n = g.size();
  LargeVector<float> strongest(n, 0.0f);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i)) continue;
    double s = 0.0;
    g.couplings(i, [&](std::size_t, double c) { s = std::max(s, c); });
    strongest[i] = static_cast<float>(s);
  }
  LargeVector<float> diag;
  if (similar_scale) {
    diag.assign(n, 0.0f);
    for (std::size_t i = 0; i < n; ++i) {
      if (g.active(i)) diag[i] = static_cast<float>(graph_diagonal(g, i));
    }
  }
  DisjointSets sets(n);
  enum : std::uint8_t { kAlone = 0, kJoined = 1, kEliminated = 2 };
  LargeVector<std::uint8_t> state(n, kAlone);
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i)) continue;
    const auto bi = g.block(i);
    g.couplings(i, [&](std::size_t j, double c) {
      if (j <= i) return;
      const auto bj = g.block(j);
      if (bi[0] / 2 != bj[0] / 2 || bi[1] / 2 != bj[1] / 2 || bi[2] / 2 != bj[2] / 2) return;
      bool join = c >= kStrength * strongest[i] && c >= kStrength * strongest[j];
      if (!join && similar_scale) {
        join = std::min(diag[i], diag[j]) >= 0.1f * std::max(diag[i], diag[j]) &&
               c >= kStrength * std::min(strongest[i], strongest[j]);
      }
      if (join) {
        sets.unite(static_cast<Index>(i), static_cast<Index>(j));
        state[i] = state[j] = kJoined;
      }
    });
  }
  // A node still alone joins the neighbour it couples to most among those strong both ways,
  // across the block border too: blocks keep aggregates compact, but on coarse levels they
  // leave too many nodes alone (the level barely shrinks and the K-cycle cost explodes).
  // Decided one node at a time, so no chain of such joins links several aggregates.
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i) || state[i] != kAlone) continue;
    double best = 0.0;
    Index pick = kNoAggregate;
    g.couplings(i, [&](std::size_t j, double c) {
      if (c > best && c >= kStrength * strongest[i] && c >= kStrength * strongest[j] &&
          state[j] != kEliminated) {
        best = c;
        pick = static_cast<Index>(j);
      }
    });
    if (pick != kNoAggregate) {
      sets.unite(static_cast<Index>(i), pick);
      state[i] = state[pick] = kJoined;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i) || state[i] != kAlone) continue;
    double total = 0.0, to_stiff = 0.0;
    bool beside_eliminated = false;
    g.couplings(i, [&](std::size_t j, double c) {
      total += c;
      if (c < kWeak * strongest[j]) to_stiff += c;
      if (state[j] == kEliminated) beside_eliminated = true;
    });
    if (!beside_eliminated && to_stiff >= 0.5 * total) state[i] = kEliminated;
  }
  strongest = {};
  agg.assign(n, kNoAggregate);
  LargeVector<Index> id(n, kNoAggregate);
  Index count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i) || state[i] == kEliminated) continue;
    const Index root = sets.find(static_cast<Index>(i));
    if (id[root] == kNoAggregate) id[root] = count++;
    agg[i] = id[root];
  }
  return count;
}

/// Pairwise aggregation (Notay's matching, without the block constraint): each node, in order,
/// pairs with the unpaired neighbour it couples to most among those strong both ways (the
/// strength test of aggregate_nodes); a node that finds none joins the pair of its strongest
/// such neighbour as a third member, and only where there is none either it stays alone. Every
/// active node gets an aggregate (none is eliminated). Used twice in a row where the block
/// aggregation stalls (white noise P leaves chains that no 2 x 2 block holds: the levels shrink
/// by only 10-25 % and the K-cycle, which visits level l 2^l times, then costs more on the deep
/// levels than on level 1). Without the third members, coarse white-noise levels paired only
/// 20 % of their nodes (47411 -> 37962 at 1024^2, one dominant coupling per node whose partner
/// was taken); with them 47411 -> 19837 after two rounds, and the 1024^2 solve took 0.88 s
/// instead of 1.35 s (one core, 13 iterations both).
template <class G>
std::size_t pair_nodes(const G& g, LargeVector<Index>& agg) {
  const std::size_t n = g.size();
  LargeVector<float> strongest(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i)) continue;
    double s = 0.0;
    g.couplings(i, [&](std::size_t, double c) { s = std::max(s, c); });
    strongest[i] = static_cast<float>(s);
  }
  agg.assign(n, kNoAggregate);
  LargeVector<std::uint8_t> size(n, 0);  // members of each pair so far
  Index count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.active(i) || agg[i] != kNoAggregate) continue;
    double best = 0.0, best_taken = 0.0;
    std::size_t pick = n, taken = n;
    g.couplings(i, [&](std::size_t j, double c) {
      if (j == i || c < kStrength * strongest[i]) return;
      if (agg[j] == kNoAggregate) {
        if (c > best) {
          best = c;
          pick = j;
        }
      } else if (c > best_taken && size[agg[j]] == 2) {
        best_taken = c;
        taken = j;
      }
    });
    if (pick == n && taken != n) {
      agg[i] = agg[taken];
      size[agg[i]] = 3;
      continue;
    }
    agg[i] = count;
    size[count] = pick != n ? 2 : 1;
    if (pick != n) agg[pick] = count;
    ++count;
  }
  return count;
}

/// The nodes of each aggregate, by counting sort: aggregate a holds
/// list[start[a]], ..., list[start[a + 1] - 1], rising.
inline Members group_members(const LargeVector<Index>& agg, std::size_t nc) {
  Members m;
  m.start.assign(nc + 1, 0);
  for (const Index a : agg) {
    if (a != kNoAggregate) ++m.start[a + 1];
  }
  std::partial_sum(m.start.begin(), m.start.end(), m.start.begin());
  m.list.resize(m.start[nc]);
  LargeVector<Index> fill(m.start.begin(), m.start.end() - 1);
  for (std::size_t i = 0; i < agg.size(); ++i) {
    if (agg[i] != kNoAggregate) m.list[fill[agg[i]]++] = static_cast<Index>(i);
  }
  return m;
}

/// The next level's Galerkin operator (see coarsen in mg_levels.hpp).
template <class G>
Level galerkin(const G& g, const LargeVector<Index>& agg, const Members& groups, std::size_t nc) {
  Level c;
  c.n = nc;
  c.extra.assign(nc, 0.0f);
  c.bx.assign(nc, 0);
  c.by.assign(nc, 0);
  c.bz.assign(nc, 0);
  const LargeVector<Index>& start = groups.start;
  const LargeVector<Index>& members = groups.list;
  // Rows are independent: each thread builds a contiguous range, then they are concatenated.
  int threads = 1;
#if defined(_OPENMP)
  threads = nc > 8192 ? omp_get_max_threads() : 1;
#endif
  std::vector<LargeVector<Index>> cols(threads);
  std::vector<LargeVector<float>> vals(threads);
  std::vector<LargeVector<std::uint32_t>> lengths(threads);
#pragma omp parallel num_threads(threads)
  {
    int t = 0;
#if defined(_OPENMP)
    t = omp_get_thread_num();
#endif
    const std::size_t begin = nc * t / threads, end = nc * (t + 1) / threads;
    std::vector<std::pair<Index, double>> entries;  // this row's couplings
    std::vector<Index> eliminated;                  // eliminated neighbours of this row
    std::vector<std::pair<Index, double>> share;    // an eliminated node's G_K
    auto add = [&](Index col, double v) {
      for (auto& e : entries) {
        if (e.first == col) {
          e.second += v;
          return;
        }
      }
      entries.emplace_back(col, v);
    };
    for (std::size_t a = begin; a < end; ++a) {
      entries.clear();
      eliminated.clear();
      double extra = 0.0;
      for (std::size_t m = start[a]; m < start[a + 1]; ++m) {
        const Index i = members[m];
        extra += g.extra(i);
        g.couplings(i, [&](std::size_t j, double cond) {
          const Index aj = agg[j];
          if (aj == a) return;  // inside the aggregate: cancels against the diagonal
          if (aj == kNoAggregate) {
            if (std::find(eliminated.begin(), eliminated.end(), static_cast<Index>(j)) ==
                eliminated.end())
              eliminated.push_back(static_cast<Index>(j));
            return;
          }
          add(aj, -cond);
        });
      }
      // Schur complement of each eliminated neighbour e (its row: d_e x_e - sum g_ej x_j):
      // couplings -G_a G_K / d_e to every other aggregate K around it, and the row sum
      // G_a (d_e - sum_K G_K) / d_e, the share of e's own row sum.
      for (const Index e : eliminated) {
        share.clear();
        double d_e = g.extra(e), lost = g.extra(e);
        g.couplings(e, [&](std::size_t j, double cond) {
          d_e += cond;
          const Index aj = agg[j];
          if (aj == kNoAggregate) {
            lost += cond;  // not reached: eliminated nodes form an independent set
            return;
          }
          for (auto& s : share) {
            if (s.first == aj) {
              s.second += cond;
              return;
            }
          }
          share.emplace_back(aj, cond);
        });
        double mine = 0.0;
        for (const auto& s : share) {
          if (s.first == a) mine = s.second;
        }
        for (const auto& s : share) {
          if (s.first != a) add(s.first, -mine * s.second / d_e);
        }
        extra += mine * lost / d_e;
      }
      for (const auto& e : entries) {
        cols[t].push_back(e.first);
        vals[t].push_back(static_cast<float>(e.second));
      }
      lengths[t].push_back(static_cast<std::uint32_t>(entries.size()));
      c.extra[a] = static_cast<float>(extra);
      const auto b = g.block(members[start[a]]);
      c.bx[a] = b[0] / 2;
      c.by[a] = b[1] / 2;
      c.bz[a] = b[2] / 2;
    }
  }
  c.row.assign(1, 0);
  c.row.reserve(nc + 1);
  for (int t = 0; t < threads; ++t) {
    for (const std::uint32_t len : lengths[t]) c.row.push_back(c.row.back() + len);
    c.col.insert(c.col.end(), cols[t].begin(), cols[t].end());
    c.val.insert(c.val.end(), vals[t].begin(), vals[t].end());
    cols[t] = {};
    vals[t] = {};
  }
  return c;
}

}  // namespace ghpf::detail::mg
