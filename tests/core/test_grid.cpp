// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "ghpf/grid/grid.hpp"

namespace ghpf {
namespace {

const GridGeometry kGeo{10, 5, 0.5, {2.0, -1.0}};

TEST(Grid, CellCentreFollowsNav2Convention) {
  const Vec2 c = kGeo.cell_center({0, 0});
  EXPECT_DOUBLE_EQ(c.x, 2.25);
  EXPECT_DOUBLE_EQ(c.y, -0.75);
  const Vec2 d = kGeo.cell_center({9, 4});
  EXPECT_DOUBLE_EQ(d.x, 2.0 + 9.5 * 0.5);
  EXPECT_DOUBLE_EQ(d.y, -1.0 + 4.5 * 0.5);
}

TEST(Grid, CellAtInvertsCellCentre) {
  for (int j = 0; j < kGeo.ny; ++j) {
    for (int i = 0; i < kGeo.nx; ++i) {
      const auto c = kGeo.cell_at(kGeo.cell_center({i, j}));
      ASSERT_TRUE(c.has_value());
      EXPECT_EQ(*c, (CellIndex{i, j}));
    }
  }
}

TEST(Grid, EdgesAndOutside) {
  EXPECT_EQ(*kGeo.cell_at({2.0, -1.0}), (CellIndex{0, 0}));
  EXPECT_EQ(*kGeo.cell_at(kGeo.upper_corner()), (CellIndex{9, 4}));  // NE corner: last cell
  EXPECT_FALSE(kGeo.cell_at({1.999, 0.0}).has_value());
  EXPECT_FALSE(kGeo.cell_at({3.0, 1.6}).has_value());
  EXPECT_FALSE(kGeo.cell_at({std::nan(""), 0.0}).has_value());
}

TEST(Grid, RowZeroIsSouth) {
  Field<int> f(kGeo, 0);
  f(3, 0) = 7;
  EXPECT_EQ(f.storage()[3], 7);  // a[j][i] with j = 0 first in memory
  f(0, 1) = 9;
  EXPECT_EQ(f.storage()[10], 9);
  EXPECT_EQ(kGeo.cell_of_index(13), (CellIndex{3, 1}));
}

}  // namespace
}  // namespace ghpf
