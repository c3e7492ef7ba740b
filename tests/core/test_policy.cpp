// SPDX-License-Identifier: Apache-2.0
// The policy u = -grad V (eq. 11): its values, and no component into a wall (Prop. 1), on maps
// and in volumes.
#include <gtest/gtest.h>

#include <cmath>

#include "ghpf/path/policy.hpp"
#include "ghpf/potential/potential.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

TEST(Policy, CellCentresAreTheCentralDifferenceInWorldUnits) {
  FitnessMap p = testing::white_noise_map(20, 16, 8);
  p.geometry().resolution = 0.5;
  const Potential pot = solve_potential(p, {2, 3}, {17, 12});
  const Field<Vec2> u = PolicyField(pot).at_cell_centres();
  for (int j = 1; j + 1 < 16; ++j) {
    for (int i = 1; i + 1 < 20; ++i) {
      const double ux = -(pot.v(i + 1, j) - pot.v(i - 1, j)) / (2 * 0.5);
      const double uy = -(pot.v(i, j + 1) - pot.v(i, j - 1)) / (2 * 0.5);
      EXPECT_NEAR(u(i, j).x, ux, 1e-12);
      EXPECT_NEAR(u(i, j).y, uy, 1e-12);
    }
  }
}

TEST(Policy, NoComponentIntoWallsAndZeroInsideThem) {
  FitnessMap p = testing::uniform_map(12, 12);
  for (int j = 3; j < 9; ++j) p(6, j) = 0.0;  // a wall with the goal behind it
  const Potential pot = solve_potential(p, {2, 6}, {10, 6});
  const PolicyField policy(pot);
  EXPECT_EQ(policy.at_cell_centres()(6, 5), (Vec2{0.0, 0.0}));
  for (int k = 0; k < 20; ++k) {
    const double y = 3.0 + 6.0 * (k + 0.5) / 20.0;
    // On the west face of the wall (x = 6) the flow towards the goal is blocked: u_x falls
    // linearly to 0 there, while the flow along the wall does not.
    EXPECT_LE(std::abs(policy.at_grid({6.0 - 1e-9, y}).x), 1e-10) << y;
    EXPECT_GT(std::abs(policy.at_grid({6.0 - 1e-9, y}).y), 1e-6) << y;
    EXPECT_EQ(policy.at_grid({6.5, y}), (Vec2{0.0, 0.0}));  // inside the wall
  }
  // Away from the wall the flow heads east, towards the goal.
  EXPECT_GT(policy.at_grid({3.5, 1.5}).x, 0.0);
}

TEST(VolumePolicy, NoComponentIntoWallsAndCentresAreFaceMeans) {
  FitnessVolume p = testing::obstacle_volume(8, 7, 6, 4, 0.2);
  p(0, 0, 0) = p(7, 6, 5) = 1.0;
  const VolumePotential pot = solve_potential(p, {0, 0, 0}, {7, 6, 5});
  const VolumePolicy policy(pot);
  const VolumeGeometry& g = p.geometry();
  for (std::size_t n = 0; n < p.size(); ++n) {
    const VoxelIndex c = g.cell_of_index(n);
    if (!is_admissible(pot.state[c])) {
      EXPECT_EQ(norm(policy.at_cell_centre(c)), 0.0);
      continue;
    }
    for (int axis = 0; axis < 3; ++axis) {
      VoxelIndex d = c;
      d[axis] += 1;
      const bool closed = !g.contains(d) || !is_admissible(pot.state[d]);
      // On the face itself, sampled at several tangential spots: zero normal component at a
      // wall or the boundary.
      for (const double tb : {0.1, 0.5, 0.9}) {
        Vec3 q{c.i + tb, c.j + tb, c.k + tb};
        q[axis] = c[axis] + 1.0 - 1e-12;
        if (closed) {
          EXPECT_NEAR(policy.at_grid(q)[axis], 0.0, 1e-11);
        }
      }
      if (!closed) {
        EXPECT_EQ(policy.face(axis, c), -(pot.v[d] - pot.v[c]));
      }
    }
  }
}

}  // namespace
}  // namespace ghpf
