// SPDX-License-Identifier: Apache-2.0
// The "optimized" D* Lite of Koenig & Likhachev (2002, Fig. 4) on a lazily cleaned binary heap.
#include "ghpf/baselines/dstar_lite.hpp"

#include "baselines/unreached.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"

namespace ghpf::baselines {

namespace {

// Heap order: smallest key on top.
struct Later {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    return a.first > b.first;
  }
};

}  // namespace

DStarLite::DStarLite(FitnessMap p, CellIndex start, CellIndex goal)
    : p_(std::move(p)), start_(start), goal_(goal), last_start_(start) {
  validate_fitness(p_);
  check_problem(p_, start_, goal_);
  const std::size_t n = p_.geometry().cell_count();
  g_.assign(n, kInf);
  rhs_.assign(n, kInf);
  queued_key_.assign(n, {kInf, kInf});
  in_queue_.assign(n, 0);
  const std::size_t t = p_.geometry().index(goal_);
  rhs_[t] = 0.0;
  update_vertex(t);
}

double DStarLite::h(std::size_t k) const {
  return octile_distance(p_.geometry(), start_, p_.geometry().cell_of_index(k));
}

DStarLite::Key DStarLite::key(std::size_t k) const {
  const double m = std::min(g_[k], rhs_[k]);
  return {m + h(k) + km_, m};
}

double DStarLite::best_rhs(std::size_t k) const {
  const GridGeometry& g = p_.geometry();
  const CellIndex c = g.cell_of_index(k);
  if (c == goal_) return 0.0;
  if (!passable(p_, c)) return kInf;
  double best = kInf;
  for (const Move& m : moves()) {
    if (!move_allowed(p_, c, m)) continue;
    const CellIndex n{c.i + m.di, c.j + m.dj};
    best = std::min(best, edge_cost(p_, c, n, m.length) + g_[g.index(n)]);
  }
  return best;
}

void DStarLite::update_vertex(std::size_t k) {
  const bool inconsistent = g_[k] != rhs_[k];
  if (inconsistent) {
    queued_key_[k] = key(k);
    in_queue_[k] = 1;
    heap_.emplace_back(queued_key_[k], k);
    std::push_heap(heap_.begin(), heap_.end(), Later{});
  } else {
    in_queue_[k] = 0;  // any heap entry of k is now stale
  }
}

std::vector<std::size_t> DStarLite::in_map_neighbours(std::size_t k) const {
  const GridGeometry& g = p_.geometry();
  const CellIndex c = g.cell_of_index(k);
  std::vector<std::size_t> out;
  out.reserve(8);
  for (const Move& m : moves()) {
    const CellIndex n{c.i + m.di, c.j + m.dj};
    if (g.contains(n)) out.push_back(g.index(n));
  }
  return out;
}

void DStarLite::compute_shortest_path() {
  const GridGeometry& g = p_.geometry();
  const std::size_t s = g.index(start_);
  for (;;) {
    // Drop stale entries: a cell re-queued with a new key, or no longer inconsistent.
    while (!heap_.empty()) {
      const auto& [k, v] = heap_.front();
      if (in_queue_[v] && queued_key_[v] == k) break;
      std::pop_heap(heap_.begin(), heap_.end(), Later{});
      heap_.pop_back();
    }
    if (heap_.empty()) return;
    const auto [k_old, u] = heap_.front();
    if (!(k_old < key(s)) && rhs_[s] == g_[s]) return;
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    heap_.pop_back();
    in_queue_[u] = 0;
    const Key k_new = key(u);
    if (k_old < k_new) {  // km grew since u was queued: re-queue with its current key
      update_vertex(u);
      continue;
    }
    ++expanded_;
    const CellIndex cu = g.cell_of_index(u);
    if (g_[u] > rhs_[u]) {  // overconsistent: settle u and relax the edges into it
      g_[u] = rhs_[u];
      if (!passable(p_, cu)) continue;
      for (const Move& m : moves()) {
        if (!move_allowed(p_, cu, m)) continue;
        const CellIndex n{cu.i + m.di, cu.j + m.dj};
        const std::size_t kn = g.index(n);
        if (n == goal_) continue;
        const double through = edge_cost(p_, n, cu, m.length) + g_[u];
        if (through < rhs_[kn]) {
          rhs_[kn] = through;
          update_vertex(kn);
        }
      }
    } else {  // underconsistent: u's cost went up; everything that leaned on it is recomputed
      g_[u] = kInf;
      rhs_[u] = best_rhs(u);
      update_vertex(u);
      for (const std::size_t kn : in_map_neighbours(u)) {
        rhs_[kn] = best_rhs(kn);
        update_vertex(kn);
      }
    }
  }
}

GridPath DStarLite::plan() {
  const GridGeometry& g = p_.geometry();
  check_problem(p_, start_, goal_);
  expanded_ = 0;
  compute_shortest_path();
  const std::size_t s = g.index(start_);
  if (!std::isfinite(g_[s]) || !std::isfinite(rhs_[s])) throw_no_path("D* Lite", start_, goal_);
  GridPath out;
  out.expanded = expanded_;
  out.cells.push_back(start_);
  CellIndex c = start_;
  // Greedy descent of c(s, s') + g(s'): with consistent g every step lowers g, so it ends.
  while (!(c == goal_)) {
    if (out.cells.size() > g.cell_count()) {
      throw Error(ErrorCode::kInternal, "D* Lite: the path extraction does not end");
    }
    double best = kInf;
    CellIndex next = c;
    double step = 0.0;
    for (const Move& m : moves()) {
      if (!move_allowed(p_, c, m)) continue;
      const CellIndex n{c.i + m.di, c.j + m.dj};
      const double e = edge_cost(p_, c, n, m.length);
      if (e + g_[g.index(n)] < best) {
        best = e + g_[g.index(n)];
        next = n;
        step = e;
      }
    }
    if (!std::isfinite(best)) throw_no_path("D* Lite", start_, goal_);
    out.cost += step;
    c = next;
    out.cells.push_back(c);
  }
  return out;
}

void DStarLite::update_cells(std::span<const CellChange> changes) {
  const GridGeometry& g = p_.geometry();
  std::vector<std::size_t> touched;
  for (const CellChange& ch : changes) {
    if (!g.contains(ch.cell)) {
      throw Error(ErrorCode::kInvalidProblem,
                  "D* Lite: changed cell (" + std::to_string(ch.cell.i) + ", " +
                      std::to_string(ch.cell.j) + ") is outside the map");
    }
    if (!(ch.fitness >= 0.0 && ch.fitness <= 1.0)) {
      throw Error(ErrorCode::kInvalidMap, "D* Lite: new P of cell (" + std::to_string(ch.cell.i) +
                                              ", " + std::to_string(ch.cell.j) + ") is " +
                                              std::to_string(ch.fitness) + ", not in [0, 1]");
    }
    p_[ch.cell] = ch.fitness;
    // Every edge whose cost or corner rule depends on this cell has both ends in its 3 x 3 block.
    touched.push_back(g.index(ch.cell));
    for (const std::size_t kn : in_map_neighbours(g.index(ch.cell))) touched.push_back(kn);
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (const std::size_t k : touched) {
    rhs_[k] = best_rhs(k);
    update_vertex(k);
  }
}

void DStarLite::move_start(CellIndex start) {
  if (!passable(p_, start)) {
    throw Error(ErrorCode::kInvalidProblem, "D* Lite: new start cell (" + std::to_string(start.i) +
                                                ", " + std::to_string(start.j) +
                                                ") is outside the map or forbidden");
  }
  start_ = start;
  km_ += octile_distance(p_.geometry(), last_start_, start_);
  last_start_ = start_;
}

}  // namespace ghpf::baselines
