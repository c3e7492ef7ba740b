// SPDX-License-Identifier: Apache-2.0
// Occupancy and nav2 costmap values to P.
#include <gtest/gtest.h>

#include <cmath>

#include "ghpf/error.hpp"
#include "ghpf/maptools/cost.hpp"

namespace ghpf::maptools {
namespace {

TEST(Occupancy, FreeOccupiedGradedUnknown) {
  Field<std::int8_t> occ({4, 1, 1.0, {}});
  occ(0, 0) = 0;
  occ(1, 0) = 100;
  occ(2, 0) = 35;
  occ(3, 0) = -1;
  const Layer l = occupancy_to_layer(occ);
  EXPECT_EQ(l(0, 0), 1.0);
  EXPECT_EQ(l(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(l(2, 0), 0.65);
  EXPECT_TRUE(is_unknown(l(3, 0)));
}

TEST(Occupancy, ValuesAsDoublesMustBeIntegersInRange) {
  Field<double> occ({2, 1, 1.0, {}}, std::vector<double>{50.0, -1.0});
  const Layer l = occupancy_values_to_layer(occ);
  EXPECT_DOUBLE_EQ(l(0, 0), 0.5);
  EXPECT_TRUE(is_unknown(l(1, 0)));
  for (const double bad : {101.0, -2.0, 12.5, std::nan("")}) {
    occ(0, 0) = bad;
    EXPECT_THROW(occupancy_values_to_layer(occ), Error) << bad;
  }
}

TEST(Costmap, Nav2CostValues) {
  Field<double> cost({6, 1, 1.0, {}}, std::vector<double>{0, 126.5 * 2, 252, 253, 254, 255});
  const Layer l = costmap_to_layer(cost);
  EXPECT_EQ(l(0, 0), 1.0);                   // FREE_SPACE
  EXPECT_EQ(l(1, 0), 0.0);                   // 253 = INSCRIBED
  EXPECT_NEAR(l(2, 0), 1.0 / 253.0, 1e-16);  // the most costly admissible cell
  EXPECT_EQ(l(3, 0), 0.0);                   // INSCRIBED_INFLATED_OBSTACLE
  EXPECT_EQ(l(4, 0), 0.0);                   // LETHAL_OBSTACLE
  EXPECT_TRUE(is_unknown(l(5, 0)));          // NO_INFORMATION
  Field<double> mid({1, 1, 1.0, {}}, std::vector<double>{100.0});
  EXPECT_DOUBLE_EQ(costmap_to_layer(mid)(0, 0), 1.0 - 100.0 / 253.0);
  for (const double bad : {256.0, -1.0, 3.5}) {
    mid(0, 0) = bad;
    try {
      costmap_to_layer(mid);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidMap);
      EXPECT_NE(std::string(e.what()).find("cell (0, 0)"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace ghpf::maptools
