// SPDX-License-Identifier: Apache-2.0
#include "ghpf/baselines/least_risk.hpp"

#include "baselines/best_first.hpp"
#include "baselines/unreached.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>

#include "ghpf/metrics/metrics.hpp"

namespace ghpf::baselines {

namespace {

LongMove make_move(int di, int dj) {
  LongMove m;
  m.di = di;
  m.dj = dj;
  // The segment from the centre of cell (0, 0) to that of (di, dj), cut by the evaluator's own
  // code, so that an edge costs exactly what evaluate_path charges for it.
  const Vec2 a{0.5, 0.5};
  const Vec2 b{0.5 + di, 0.5 + dj};
  const double len = std::hypot(static_cast<double>(di), static_cast<double>(dj));
  for (const SegmentPiece<2>& piece : segment_pieces(a, b)) {
    m.cells.push_back({static_cast<int>(std::floor(piece.mid.x)),
                       static_cast<int>(std::floor(piece.mid.y)), piece.fraction * len});
  }
  return m;
}

}  // namespace

const std::array<LongMove, 16>& long_moves() {
  static const std::array<LongMove, 16> kMoves{
      make_move(1, 0),   make_move(0, 1),   make_move(-1, 0),  make_move(0, -1),
      make_move(1, 1),   make_move(-1, 1),  make_move(-1, -1), make_move(1, -1),
      make_move(2, 1),   make_move(1, 2),   make_move(-1, 2),  make_move(-2, 1),
      make_move(-2, -1), make_move(-1, -2), make_move(1, -2),  make_move(2, -1)};
  return kMoves;
}

double long_move_cost(const FitnessMap& p, CellIndex c, const LongMove& m) {
  if (std::abs(m.di) == 1 && std::abs(m.dj) == 1 &&
      !(passable(p, {c.i + m.di, c.j}) && passable(p, {c.i, c.j + m.dj}))) {
    return kInf;
  }
  double cost = 0.0;
  for (const LongMove::Piece& piece : m.cells) {
    const CellIndex k{c.i + piece.di, c.j + piece.dj};
    if (!passable(p, k)) return kInf;
    cost += piece.length / p[k];
  }
  return cost * p.geometry().resolution;
}

GridPath least_risk(const FitnessMap& p, CellIndex start, CellIndex goal) {
  check_problem(p, start, goal);
  const GridGeometry& g = p.geometry();
  const auto heuristic = [&](CellIndex c) {
    return g.resolution *
           std::hypot(static_cast<double>(c.i - goal.i), static_cast<double>(c.j - goal.j));
  };
  return detail::best_first(g, start, goal, "least-risk", heuristic,
                            [&](CellIndex c, auto&& visit) {
                              for (const LongMove& m : long_moves()) {
                                const CellIndex n{c.i + m.di, c.j + m.dj};
                                if (g.contains(n)) visit(n, long_move_cost(p, c, m));
                              }
                            });
}

}  // namespace ghpf::baselines
