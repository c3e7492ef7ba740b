// SPDX-License-Identifier: Apache-2.0
#include "ghpf/baselines/grid_graph.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include "ghpf/error.hpp"

namespace ghpf::baselines {

namespace {

std::string cell_text(CellIndex c) {
  return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")";
}

void check_endpoint(const FitnessMap& p, CellIndex c, const char* what) {
  const GridGeometry& g = p.geometry();
  if (!g.contains(c)) {
    throw Error(ErrorCode::kInvalidProblem, std::string(what) + " cell " + cell_text(c) +
                                                " is outside the " + std::to_string(g.nx) + " x " +
                                                std::to_string(g.ny) + " map");
  }
  if (!(p[c] > 0.0)) {
    throw Error(ErrorCode::kInvalidProblem,
                std::string(what) + " cell " + cell_text(c) + " is forbidden (P = 0)");
  }
}

}  // namespace

const std::array<Move, 8>& moves() {
  static constexpr double kDiag = std::numbers::sqrt2;
  static const std::array<Move, 8> kMoves = {{{1, 0, 1.0},
                                              {0, 1, 1.0},
                                              {-1, 0, 1.0},
                                              {0, -1, 1.0},
                                              {1, 1, kDiag},
                                              {-1, 1, kDiag},
                                              {-1, -1, kDiag},
                                              {1, -1, kDiag}}};
  return kMoves;
}

bool move_allowed(const FitnessMap& p, CellIndex c, const Move& m) {
  if (!passable(p, {c.i + m.di, c.j + m.dj})) return false;
  if (m.di == 0 || m.dj == 0) return true;
  return passable(p, {c.i + m.di, c.j}) && passable(p, {c.i, c.j + m.dj});
}

double octile_distance(const GridGeometry& g, CellIndex a, CellIndex b) {
  const int dx = std::abs(a.i - b.i);
  const int dy = std::abs(a.j - b.j);
  const int lo = std::min(dx, dy);
  const int hi = std::max(dx, dy);
  return g.resolution * ((hi - lo) + std::numbers::sqrt2 * lo);
}

void check_problem(const FitnessMap& p, CellIndex start, CellIndex goal) {
  if (start == goal && p.geometry().contains(start)) {
    throw Error(ErrorCode::kInvalidProblem,
                "start and goal lie in the same cell " + cell_text(start) + "; nothing to plan");
  }
  check_endpoint(p, start, "start");
  check_endpoint(p, goal, "goal");
}

void throw_no_path(const char* planner, CellIndex start, CellIndex goal) {
  throw Error(ErrorCode::kNoPath, std::string("no path (") + planner + "): goal cell " +
                                      cell_text(goal) + " is not connected to start cell " +
                                      cell_text(start) + " through cells with P > 0");
}

std::vector<Vec2> world_path(const GridGeometry& g, std::span<const CellIndex> cells, Vec2 start,
                             Vec2 goal) {
  std::vector<Vec2> out;
  out.reserve(cells.size() + 2);
  const auto push = [&out](Vec2 v) {
    if (out.empty() || !(out.back() == v)) out.push_back(v);
  };
  push(start);
  for (const CellIndex c : cells) push(g.cell_center(c));
  push(goal);
  return out;
}

double path_cost(const FitnessMap& p, std::span<const CellIndex> cells) {
  double cost = 0.0;
  for (std::size_t k = 0; k + 1 < cells.size(); ++k) {
    const int di = cells[k + 1].i - cells[k].i;
    const int dj = cells[k + 1].j - cells[k].j;
    const double length = (di != 0 && dj != 0) ? std::numbers::sqrt2 : 1.0;
    cost += edge_cost(p, cells[k], cells[k + 1], length);
  }
  return cost;
}

}  // namespace ghpf::baselines
