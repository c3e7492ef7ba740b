// SPDX-License-Identifier: Apache-2.0
// The 7-point GHPF solve: an exact layered solution, cell roles and error codes, and the one-layer
// volume as the map. (The residual, maximum principle and Dirichlet energy bodies run on volumes
// and maps alike: test_potential_properties.cpp, test_solvers.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "field_checks.hpp"
#include "ghpf/error.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"
#include "problems.hpp"

namespace ghpf {
namespace {

TEST(VolumePotential, LayeredSlabIsPiecewiseLinear) {
  // P constant per layer across z: the exact solution between source and sink layers is
  // piecewise linear with slopes inversely proportional to P; with a source and a sink voxel in
  // a 1 x 1 column it is exact at the voxel centres (series conductances).
  FitnessVolume p = testing::uniform_volume(1, 1, 6);
  const double layer[6] = {1.0, 0.5, 0.25, 1.0, 0.8, 1.0};
  for (int k = 0; k < 6; ++k) p(0, 0, k) = layer[k];
  const VolumePotential pot = solve_potential(p, {0, 0, 0}, {0, 0, 5});
  double resistance[6] = {};
  double total = 0.0;
  for (int k = 0; k < 5; ++k) total += resistance[k] = 1.0 / testing::hm(layer[k], layer[k + 1]);
  double v = 1.0;
  for (int k = 1; k < 5; ++k) {
    v -= resistance[k - 1] / total;
    EXPECT_NEAR(pot.v(0, 0, k), v, 1e-10) << k;
  }
}

TEST(VolumePotential, RolesAndErrors) {
  FitnessVolume p = testing::uniform_volume(6, 5, 4);
  // A sealed pocket: voxel (4, 3, 2) boxed in by P = 0 on all six sides.
  for (const VoxelIndex w : {VoxelIndex{3, 3, 2}, VoxelIndex{5, 3, 2}, VoxelIndex{4, 2, 2},
                             VoxelIndex{4, 4, 2}, VoxelIndex{4, 3, 1}, VoxelIndex{4, 3, 3}}) {
    p[w] = 0.0;
  }
  const VolumePotential pot = solve_potential(p, {0, 0, 0}, {5, 4, 3});
  EXPECT_EQ(pot.state(4, 3, 2), CellState::kExcluded);
  EXPECT_EQ(pot.v(4, 3, 2), 1.0);
  EXPECT_EQ(pot.state(3, 3, 2), CellState::kForbidden);
  EXPECT_EQ(pot.excluded_cells, 1u);
  EXPECT_EQ(pot.forbidden_cells, 6u);
  EXPECT_EQ(pot.state(0, 0, 0), CellState::kSource);
  EXPECT_EQ(pot.state(5, 4, 3), CellState::kSink);

  auto code_of = [&](VoxelIndex s, VoxelIndex t) {
    try {
      (void)solve_potential(p, s, t);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::kInternal;
  };
  EXPECT_EQ(code_of({6, 0, 0}, {5, 4, 3}), ErrorCode::kInvalidProblem);   // outside
  EXPECT_EQ(code_of({0, 0, -1}, {5, 4, 3}), ErrorCode::kInvalidProblem);  // outside
  EXPECT_EQ(code_of({3, 3, 2}, {5, 4, 3}), ErrorCode::kInvalidProblem);   // forbidden
  EXPECT_EQ(code_of({1, 1, 1}, {1, 1, 1}), ErrorCode::kInvalidProblem);   // same voxel
  EXPECT_EQ(code_of({0, 0, 0}, {4, 3, 2}), ErrorCode::kNoPath);           // sealed pocket
  FitnessVolume bad = p;
  bad(2, 2, 2) = 1.5;
  EXPECT_THROW(
      {
        try {
          (void)solve_potential(bad, {0, 0, 0}, {5, 4, 3});
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::kInvalidMap);
          EXPECT_NE(std::string(e.what()).find("(2, 2, 2)"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  // With a floor the pocket joins: nothing is forbidden or excluded.
  PotentialOptions floored;
  floored.floor = 1e-3;
  const VolumePotential f = solve_potential(p, {0, 0, 0}, {4, 3, 2}, floored);
  EXPECT_EQ(f.forbidden_cells + f.excluded_cells, 0u);
  EXPECT_LT(f.v(3, 3, 2), 1.0);
}

TEST(VolumePotential, OneLayerVolumeMatchesThe2dSolve) {
  // nz = 1: the 7-point system is the 5-point one, so V equals the 2D solve of the same P.
  const FitnessMap p2 = [] {
    FitnessMap m(GridGeometry{13, 9, 1.0, {0.0, 0.0}}, 1.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.05, 1.0);
    for (double& v : m.storage()) v = u(rng);
    return m;
  }();
  FitnessVolume p3(VolumeGeometry{13, 9, 1, 1.0, {}}, p2.storage());
  const Potential a = solve_potential(p2, {1, 2}, {11, 7});
  const VolumePotential b = solve_potential(p3, {1, 2, 0}, {11, 7, 0});
  for (std::size_t c = 0; c < p2.size(); ++c) {
    EXPECT_NEAR(a.v.storage()[c], b.v.storage()[c], 1e-9) << c;
  }
}

}  // namespace
}  // namespace ghpf
