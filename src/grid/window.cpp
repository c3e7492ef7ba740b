// SPDX-License-Identifier: Apache-2.0
#include "ghpf/grid/window.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "ghpf/error.hpp"

namespace ghpf {

namespace {

std::string voxel_text(VoxelIndex c) {
  return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ", " + std::to_string(c.k) + ")";
}

}  // namespace

VolumeWindow window_around(const FitnessVolume& p, VoxelIndex a, VoxelIndex b, int margin) {
  const VolumeGeometry& g = p.geometry();
  if (margin < 0) {
    throw Error(ErrorCode::kUsage, "window margin " + std::to_string(margin) + " is negative");
  }
  for (const VoxelIndex c : {a, b}) {
    if (!g.contains(c)) {
      throw Error(ErrorCode::kInvalidProblem, "window corner voxel (" + std::to_string(c.i) + ", " +
                                                  std::to_string(c.j) + ", " + std::to_string(c.k) +
                                                  ") is outside the volume");
    }
  }
  VolumeWindow out;
  VoxelIndex hi;
  for (int axis = 0; axis < 3; ++axis) {
    // In 64 bits: a margin near INT_MAX must clip, not overflow.
    const long long lo_axis = static_cast<long long>(std::min(a[axis], b[axis])) - margin;
    const long long hi_axis = static_cast<long long>(std::max(a[axis], b[axis])) + margin;
    out.offset[axis] = static_cast<int>(std::max(0LL, lo_axis));
    hi[axis] = static_cast<int>(std::min(static_cast<long long>(g.extent(axis) - 1), hi_axis));
  }
  VolumeGeometry w = g;
  w.nx = hi.i - out.offset.i + 1;
  w.ny = hi.j - out.offset.j + 1;
  w.nz = hi.k - out.offset.k + 1;
  w.origin = g.grid_to_world({static_cast<double>(out.offset.i), static_cast<double>(out.offset.j),
                              static_cast<double>(out.offset.k)});
  out.p = FitnessVolume(w, 0.0);
  for (int k = 0; k < w.nz; ++k) {
    for (int j = 0; j < w.ny; ++j) {
      for (int i = 0; i < w.nx; ++i) {
        out.p(i, j, k) = p(out.offset.i + i, out.offset.j + j, out.offset.k + k);
      }
    }
  }
  return out;
}

VoxelPairPlan plan_voxel_pair(const FitnessVolume& p, VoxelIndex a, VoxelIndex b, int margin,
                              const PlanOptions& options, const SolveControl& control) {
  // Voxel centres of the whole volume: the window keeps world coordinates, so the same points.
  const Vec3 start = p.geometry().cell_center(a);
  const Vec3 goal = p.geometry().cell_center(b);
  if (margin < 0) return {plan(p, start, goal, options, control), p.size()};
  // The checks that do not depend on the window, on the whole volume, so that their messages
  // name its voxels (the solve on the window would name the window's); as solve_potential says.
  const VolumeWindow w = window_around(p, a, b, margin);  // checks that a and b lie in p
  if (a == b) {
    throw Error(ErrorCode::kInvalidProblem,
                "start and goal lie in the same voxel " + voxel_text(a) + "; nothing to plan");
  }
  for (const auto& [what, c] : {std::pair{"start", a}, std::pair{"goal", b}}) {
    if (!(std::max(p[c], options.potential.floor) > 0.0)) {
      throw Error(ErrorCode::kInvalidProblem,
                  std::string(what) + " voxel " + voxel_text(c) + " is forbidden (P = 0)");
    }
  }
  try {
    return {plan(w.p, start, goal, options, control), w.p.size()};
  } catch (const Error& e) {
    if (e.code() != ErrorCode::kNoPath) throw;
    const VolumeGeometry& g = w.p.geometry();
    const VoxelIndex hi{w.offset.i + g.nx - 1, w.offset.j + g.ny - 1, w.offset.k + g.nz - 1};
    throw Error(ErrorCode::kNoPath, "no path inside the window " + voxel_text(w.offset) + " .. " +
                                        voxel_text(hi) + ": goal voxel " + voxel_text(b) +
                                        " is not connected to start voxel " + voxel_text(a) +
                                        " through voxels with P > 0 there");
  }
}

}  // namespace ghpf
