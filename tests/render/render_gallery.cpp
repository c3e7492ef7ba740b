// SPDX-License-Identifier: Apache-2.0
// Writes a few pictures to look at: `render_gallery DIR` (PNG files). Not a test: a way to
// judge the renderer by eye on real solves, where the unit tests use hand-made fields.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>

#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "render/scenes.hpp"

namespace {

using namespace ghpf;
using render::test::geometry;
using render::test::make_map;

void plan_picture(const std::string& file, const FitnessMap& map, CellIndex s, CellIndex t,
                  render::PictureOptions options, double floor = 0.0) {
  PotentialOptions po;
  po.floor = floor;
  const Potential pot = solve_potential(map, s, t, po);
  const PolicyField policy(pot);
  const Field<Vec2> u = policy.at_cell_centres();
  const GridGeometry& g = map.geometry();
  render::PlanScene scene;
  scene.fitness = &map;
  scene.potential = &pot;
  scene.policy = &u;
  scene.paths = {trace_path(pot, policy, g.cell_center(s), g.cell_center(t)).points};
  scene.starts = {g.cell_center(s)};
  scene.goals = {g.cell_center(t)};
  io::write_png(file, render::draw_plan(scene, options));
}

double smooth_noise(int i, int j, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 6.283);
  double s = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double a = u(rng), b = u(rng), c = u(rng);
    const double f = (k + 1) / scale;
    s +=
        std::sin(f * (i * std::cos(a) + j * std::sin(a)) + b) * std::cos(f * 0.7 * j + c) / (k + 1);
  }
  return std::clamp(0.5 + 0.45 * s, 0.0, 1.0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: render_gallery OUTPUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];

  // Rooms: walls with doors, a low-fitness patch, a non-zero origin and resolution.
  const FitnessMap rooms = make_map(geometry(120, 90, 0.05, {-3.0, 1.5}), [](int i, int j) {
    if ((i == 40 || i == 80) && !(j > 60 && j < 70) && !(j > 15 && j < 22)) return 0.0;
    if (j == 45 && i > 80 && i < 110) return 0.0;
    if (i > 50 && i < 70 && j > 30 && j < 60) return 0.15;
    return 1.0;
  });
  plan_picture(dir + "/rooms.png", rooms, {10, 10}, {110, 80}, {});

  // Fig. 9-like: a floor gives a field inside the walls.
  plan_picture(dir + "/rooms_floor.png", rooms, {10, 10}, {110, 80}, {}, 0.02);

  // Fig. 18-like: smooth noise as P.
  const FitnessMap noise =
      make_map(geometry(160, 160), [](int i, int j) { return smooth_noise(i, j, 20.0, 3); });
  plan_picture(dir + "/noise.png", noise, {8, 150}, {150, 10}, {});

  // A tiny map: crisp cells, arrows in every other cell.
  const FitnessMap tiny =
      make_map(geometry(8, 5), [](int i, int j) { return i == 4 && j < 3 ? 0.0 : 1.0 - 0.1 * j; });
  render::PictureOptions big;
  big.max_side_px = 640;
  plan_picture(dir + "/tiny.png", tiny, {1, 1}, {7, 1}, big);

  // A large solved map: tint, contours and arrows when scaling down.
  const FitnessMap terrain = make_map(geometry(1500, 1000, 0.2), [](int i, int j) {
    const double p = smooth_noise(i, j, 120.0, 11);
    return p < 0.2 ? 0.0 : p;
  });
  plan_picture(dir + "/terrain_large.png", terrain, {60, 60}, {1440, 940}, {});

  // A large map, scaled down by area averaging, with a fine checker in one corner.
  const FitnessMap large = make_map(geometry(3000, 2000), [](int i, int j) {
    if (i < 600 && j > 1400) return (i + j) % 2 ? 1.0 : 0.0;
    return smooth_noise(i, j, 300.0, 5);
  });
  render::PlanScene scene;
  scene.fitness = &large;
  scene.paths = {{{100, 100}, {1500, 900}, {2900, 1900}}, {{100, 100}, {2900, 100}, {2900, 1900}}};
  scene.starts = {{100, 100}};
  scene.goals = {{2900, 1900}};
  io::write_png(dir + "/large.png", render::draw_plan(scene, {}));
  return 0;
}
