// SPDX-License-Identifier: Apache-2.0
#include "table_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <string>

#include "bench_maps.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::bench {

namespace {

constexpr TableKind kKinds[] = {TableKind::kUniform,        TableKind::kNoise,
                                TableKind::kObstaclesFloor, TableKind::kObstaclesZero,
                                TableKind::kMaze,           TableKind::kTerrain};

FitnessMap square(int n) {
  return FitnessMap(GridGeometry{n, n, 1.0, {0.0, 0.0}}, 1.0);
}

FitnessMap maze(int n, const std::filesystem::path& file) {
  const FitnessMap source = io::read_movingai_map(file);
  const GridGeometry& g = source.geometry();
  FitnessMap p = square(n);
  // Nearest-cell upscaling keeps the walls exact: a one-cell corridor becomes n/512 cells wide.
  const double scale = n >= std::min(g.nx, g.ny) ? static_cast<double>(g.nx) / n : 1.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int si = std::min(g.nx - 1, static_cast<int>(i * scale));
      const int sj = std::min(g.ny - 1, static_cast<int>(j * scale));
      p(i, j) = source(si, sj);
    }
  }
  return p;
}

FitnessMap terrain(int n, const std::filesystem::path& file) {
  const io::NpyArray dem = io::read_npy(file);
  if (dem.shape.size() != 2) throw Error(ErrorCode::kFormat, file.string() + ": not a 2D array");
  const int rows = static_cast<int>(dem.shape[0]);
  const int cols = static_cast<int>(dem.shape[1]);
  auto z = [&](int c, int r) {  // r counted from the south (row 0 of the file is north)
    return dem.data[static_cast<std::size_t>(rows - 1 - r) * cols + c];
  };
  // Bilinear elevation at continuous source coordinates (cell centres at integers).
  auto height = [&](double x, double y) {
    x = std::clamp(x, 0.0, cols - 1.0);
    y = std::clamp(y, 0.0, rows - 1.0);
    const int x0 = std::min(static_cast<int>(x), cols - 2);
    const int y0 = std::min(static_cast<int>(y), rows - 2);
    const double fx = x - x0;
    const double fy = y - y0;
    return (1 - fx) * (1 - fy) * z(x0, y0) + fx * (1 - fy) * z(x0 + 1, y0) +
           (1 - fx) * fy * z(x0, y0 + 1) + fx * fy * z(x0 + 1, y0 + 1);
  };
  constexpr double kDemCell = 90.0;  // metres, 3 arc-seconds (data README)
  const double sx = static_cast<double>(cols) / n;
  const double sy = static_cast<double>(rows) / n;
  FitnessMap p = square(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * sx - 0.5;
      const double y = (j + 0.5) * sy - 0.5;
      const double dzdx = (height(x + 0.5 * sx, y) - height(x - 0.5 * sx, y)) / (sx * kDemCell);
      const double dzdy = (height(x, y + 0.5 * sy) - height(x, y - 0.5 * sy)) / (sy * kDemCell);
      const double slope = std::hypot(dzdx, dzdy);
      p(i, j) = 0.01 + 0.99 * std::exp(-(slope / 0.25) * (slope / 0.25));
    }
  }
  return p;
}

double distance2(CellIndex a, CellIndex b) {
  const double di = a.i - b.i;
  const double dj = a.j - b.j;
  return di * di + dj * dj;
}

// The P > 0 cell nearest to `target` among those with mask[c] (all when mask is empty).
CellIndex nearest_admissible(const FitnessMap& p, CellIndex target,
                             const std::vector<std::uint8_t>& mask) {
  const GridGeometry& g = p.geometry();
  CellIndex best{-1, -1};
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < g.cell_count(); ++k) {
    if (!(p.storage()[k] > 0.0) || (!mask.empty() && !mask[k])) continue;
    const CellIndex c = g.cell_of_index(k);
    if (const double d = distance2(c, target); d < best_d) {
      best_d = d;
      best = c;
    }
  }
  if (best.i < 0) throw Error(ErrorCode::kInvalidProblem, "benchmark map has no admissible cell");
  return best;
}

std::vector<std::uint8_t> connected_to(const FitnessMap& p, CellIndex from) {
  const GridGeometry& g = p.geometry();
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::deque<CellIndex> queue{from};
  seen[g.index(from)] = 1;
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    for (const CellIndex d : {CellIndex{c.i + 1, c.j}, CellIndex{c.i - 1, c.j},
                              CellIndex{c.i, c.j + 1}, CellIndex{c.i, c.j - 1}}) {
      if (g.contains(d) && p[d] > 0.0 && !seen[g.index(d)]) {
        seen[g.index(d)] = 1;
        queue.push_back(d);
      }
    }
  }
  return seen;
}

FitnessMap make_map(TableKind kind, int n, const MapSources& sources) {
  switch (kind) {
    case TableKind::kUniform:
      return generated_map(MapKind::kUniform, n);
    case TableKind::kNoise:
      return generated_map(MapKind::kWhiteNoise, n);
    case TableKind::kObstaclesFloor:
      return generated_map(MapKind::kObstaclesFloor, n);
    case TableKind::kObstaclesZero:
      return generated_map(MapKind::kObstacles, n);
    case TableKind::kMaze:
      return maze(n, sources.maze);
    case TableKind::kTerrain:
      return terrain(n, sources.terrain);
  }
  throw Error(ErrorCode::kInternal, "unknown table kind");
}

FitnessVolume draw_volume(TableKind kind, int n, std::uint32_t seed) {
  FitnessVolume p(VolumeGeometry{n, n, n, 1.0, {0.0, 0.0, 0.0}}, 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : p.storage()) {
    if (kind == TableKind::kNoise) v = 0.01 + 0.99 * u(rng);
    if (kind == TableKind::kObstaclesFloor) v = u(rng) < 0.3 ? 1e-6 : 1.0;
    if (kind == TableKind::kObstaclesZero) v = u(rng) < 0.3 ? 0.0 : 1.0;
  }
  return p;
}

}  // namespace

bool has_volume(TableKind kind) {
  return kind != TableKind::kMaze && kind != TableKind::kTerrain;
}

VolumeProblem make_volume_problem(TableKind kind, int n) {
  if (!has_volume(kind)) {
    throw Error(ErrorCode::kUsage, std::string(table_kind_name(kind)) + " has no 3D form");
  }
  const int a = n / 8;
  const int b = n - n / 8 - 1;
  for (std::uint32_t seed = 12345;; ++seed) {
    VolumeProblem t{draw_volume(kind, n, seed), {a, a, a}, {b, b, b}};
    t.p[t.start] = 1.0;
    t.p[t.goal] = 1.0;
    if (kind != TableKind::kObstaclesFloor && kind != TableKind::kObstaclesZero) return t;
    FitnessVolume zeros = draw_volume(TableKind::kObstaclesZero, n, seed);
    zeros[t.start] = zeros[t.goal] = 1.0;
    VolumePotential roles;
    try {
      classify_cells(zeros, t.start, t.goal, roles);
      return t;
    } catch (const Error& e) {
      if (e.code() != ErrorCode::kNoPath) throw;
    }
  }
}

std::string_view table_kind_name(TableKind kind) {
  switch (kind) {
    case TableKind::kUniform:
      return "uniform";
    case TableKind::kNoise:
      return "noise";
    case TableKind::kObstaclesFloor:
      return "obstacles_1e-6";
    case TableKind::kObstaclesZero:
      return "obstacles_0";
    case TableKind::kMaze:
      return "maze";
    case TableKind::kTerrain:
      return "terrain";
  }
  return "?";
}

std::optional<TableKind> parse_table_kind(std::string_view name) {
  for (TableKind k : kKinds) {
    if (table_kind_name(k) == name) return k;
  }
  return std::nullopt;
}

std::vector<TableKind> all_table_kinds() {
  return {std::begin(kKinds), std::end(kKinds)};
}

TableProblem make_table_problem(TableKind kind, int n, const MapSources& sources) {
  TableProblem t{make_map(kind, n, sources), {}, {}};
  t.start = nearest_admissible(t.p, bench_start(n), {});
  t.goal = nearest_admissible(t.p, bench_goal(n), connected_to(t.p, t.start));
  return t;
}

}  // namespace ghpf::bench
