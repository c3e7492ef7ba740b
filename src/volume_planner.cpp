// SPDX-License-Identifier: Apache-2.0
#include "ghpf/volume_planner.hpp"

#include <chrono>
#include <sstream>

#include "ghpf/error.hpp"

namespace ghpf {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

VoxelIndex locate(const VolumeGeometry& geometry, Vec3 point, const char* what) {
  const std::optional<VoxelIndex> c = geometry.voxel_at(point);
  if (!c) {
    const Vec3 lo = geometry.lower_corner();
    const Vec3 hi = geometry.upper_corner();
    std::ostringstream msg;
    msg << what << " (" << point.x << ", " << point.y << ", " << point.z
        << ") m is outside the volume [" << lo.x << ", " << hi.x << "] x [" << lo.y << ", " << hi.y
        << "] x [" << lo.z << ", " << hi.z << "] m";
    throw Error(ErrorCode::kInvalidProblem, msg.str());
  }
  return *c;
}

VolumePlanResult plan(const FitnessVolume& p, Vec3 start, Vec3 goal, const PlanOptions& options,
                      const SolveControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  const VoxelIndex start_voxel = locate(p.geometry(), start, "start");
  const VoxelIndex goal_voxel = locate(p.geometry(), goal, "goal");
  VolumePlanResult r;
  r.potential = solve_potential(p, start_voxel, goal_voxel, options.potential, control);
  r.times.solve = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const VolumePolicy policy(r.potential);
  r.path = trace_path(r.potential, policy, start, goal, options.trace);
  r.times.trace = seconds_since(t1);
  r.metrics = evaluate_path(p, r.path.points);
  r.times.total = seconds_since(t0);
  return r;
}

}  // namespace ghpf
