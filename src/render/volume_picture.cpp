// SPDX-License-Identifier: Apache-2.0
#include "ghpf/render/volume_picture.hpp"

#include <algorithm>
#include <limits>

#include "ghpf/error.hpp"

namespace ghpf::render {

namespace {

// A plane of the volume: the two volume axes that become the picture's x and y, and the
// voxel index along the third (or -1 for the projection along it).
struct Plane {
  int across = 0;  // volume axis drawn left to right
  int upward = 1;  // volume axis drawn bottom to top
  int normal = 2;
  int layer = -1;
};

Vec2 project(const Plane& plane, Vec3 p) {
  return {p[plane.across], p[plane.upward]};
}

GridGeometry plane_geometry(const VolumeGeometry& g, const Plane& plane) {
  return {g.extent(plane.across),
          g.extent(plane.upward),
          g.resolution,
          {g.origin[plane.across], g.origin[plane.upward]}};
}

VoxelIndex voxel_of(const Plane& plane, int a, int b, int layer) {
  VoxelIndex c;
  c[plane.across] = a;
  c[plane.upward] = b;
  c[plane.normal] = layer;
  return c;
}

// P of the plane (a slice, or the smallest P over each column of the projection), and V and
// the states of a slice as a 2D potential for draw_plan.
struct Panel {
  FitnessMap fitness;
  Potential potential;
  bool has_potential = false;
};

Panel make_panel(const VolumeScene& scene, const Plane& plane) {
  const FitnessVolume& p = *scene.fitness;
  const VolumeGeometry& g = p.geometry();
  Panel out;
  out.fitness = FitnessMap(plane_geometry(g, plane), 1.0);
  const int na = g.extent(plane.across);
  const int nb = g.extent(plane.upward);
  const bool slice = plane.layer >= 0;
  out.has_potential = slice && scene.potential != nullptr;
  if (out.has_potential) {
    out.potential.v = Field<double>(out.fitness.geometry(), 1.0);
    out.potential.state = Field<CellState>(out.fitness.geometry(), CellState::kForbidden);
  }
  for (int b = 0; b < nb; ++b) {
    for (int a = 0; a < na; ++a) {
      if (slice) {
        const VoxelIndex c = voxel_of(plane, a, b, plane.layer);
        out.fitness(a, b) = p[c];
        if (out.has_potential) {
          out.potential.v(a, b) = scene.potential->v[c];
          out.potential.state(a, b) = scene.potential->state[c];
        }
        continue;
      }
      double lowest = 1.0;
      for (int n = 0; n < g.extent(plane.normal); ++n) {
        lowest = std::min(lowest, p[voxel_of(plane, a, b, n)]);
      }
      out.fitness(a, b) = lowest;
    }
  }
  return out;
}

RgbImage draw_panel(const VolumeScene& scene, const Plane& plane, const PictureOptions& options) {
  const Panel panel = make_panel(scene, plane);
  PlanScene s;
  s.fitness = &panel.fitness;
  s.potential = panel.has_potential ? &panel.potential : nullptr;
  for (const std::vector<Vec3>& path3 : scene.paths) {
    std::vector<Vec2> path;
    for (const Vec3& q : path3) path.push_back(project(plane, q));
    s.paths.push_back(std::move(path));
  }
  for (const Vec3& q : scene.starts) s.starts.push_back(project(plane, q));
  s.goals.push_back(project(plane, scene.goal));
  PictureOptions o = options;
  o.arrows = false;
  return draw_plan(s, o);
}

void paste(RgbImage& into, const RgbImage& panel, int x0, int y0) {
  for (int y = 0; y < panel.height; ++y) {
    std::copy_n(&panel.rgb[static_cast<std::size_t>(y) * panel.width * 3],
                static_cast<std::size_t>(panel.width) * 3,
                &into.rgb[(static_cast<std::size_t>(y0 + y) * into.width + x0) * 3]);
  }
}

}  // namespace

RgbImage draw_volume_plan(const VolumeScene& scene, const PictureOptions& options) {
  if (scene.fitness == nullptr) throw Error(ErrorCode::kUsage, "draw_volume_plan: no volume");
  const VolumeGeometry& g = scene.fitness->geometry();
  // The slices go through the first path's middle point (the first start, or the goal, when
  // there is no path).
  const Vec3 middle = !scene.paths.empty() && !scene.paths.front().empty()
                          ? scene.paths.front()[scene.paths.front().size() / 2]
                      : !scene.starts.empty() ? scene.starts.front()
                                              : scene.goal;
  const VoxelIndex c = g.cell_at(middle).value_or(VoxelIndex{g.nx / 2, g.ny / 2, g.nz / 2});
  const RgbImage panels[4] = {
      draw_panel(scene, {0, 1, 2, c.k}, options),
      draw_panel(scene, {0, 1, 2, -1}, options),
      draw_panel(scene, {0, 2, 1, c.j}, options),
      draw_panel(scene, {1, 2, 0, c.i}, options),
  };
  constexpr int kGap = 8;
  const int left = std::max(panels[0].width, panels[2].width);
  const int right = std::max(panels[1].width, panels[3].width);
  const int top = std::max(panels[0].height, panels[1].height);
  const int bottom = std::max(panels[2].height, panels[3].height);
  RgbImage out;
  out.width = left + kGap + right;
  out.height = top + kGap + bottom;
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  paste(out, panels[0], 0, 0);
  paste(out, panels[1], left + kGap, 0);
  paste(out, panels[2], 0, top + kGap);
  paste(out, panels[3], left + kGap, top + kGap);
  return out;
}

}  // namespace ghpf::render
