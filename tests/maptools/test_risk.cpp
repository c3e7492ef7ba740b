// SPDX-License-Identifier: Apache-2.0
// Risk levels (risk = 1/P, eq. 5) and the share of a path's length inside them.
#include <gtest/gtest.h>

#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/maptools/risk.hpp"

namespace ghpf::maptools {
namespace {

TEST(RiskLevels, InverseRiskThresholdsOfTheMaximum) {
  // Risks 1/P: 1, 2, 4, 5, 10 (max), inf (P = 0, above every level but not counted in areas).
  const FitnessMap p({6, 1, 1.0, {}}, std::vector<double>{1.0, 0.5, 0.25, 0.2, 0.1, 0.0});
  const std::vector<double> fractions{0.95, 0.45};
  const RiskLevels r = risk_levels(p, fractions);
  EXPECT_DOUBLE_EQ(r.max_risk, 10.0);
  ASSERT_EQ(r.thresholds.size(), 2u);
  EXPECT_DOUBLE_EQ(r.thresholds[0], 4.5);  // ascending fractions
  EXPECT_DOUBLE_EQ(r.thresholds[1], 9.5);
  const std::vector<int> want{0, 0, 0, 1, 2, 2};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r.level(i, 0), want[static_cast<std::size_t>(i)]) << i;
  EXPECT_DOUBLE_EQ(r.area_share[0], 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(r.area_share[1], 1.0 / 5.0);
  const FitnessMap shade = risk_shade(r);
  EXPECT_EQ(shade(0, 0), 1.0);
  EXPECT_EQ(shade(3, 0), 0.5);
  EXPECT_EQ(shade(4, 0), 0.0);
}

TEST(RiskLevels, ComplementRisk) {
  const FitnessMap p({4, 1, 1.0, {}}, std::vector<double>{1.0, 0.6, 0.2, 0.1});
  const std::vector<double> fractions{0.85};
  const RiskLevels r = risk_levels(p, fractions, RiskMeasure::kComplement);
  EXPECT_DOUBLE_EQ(r.max_risk, 0.9);
  const std::vector<int> want{0, 0, 1, 1};  // 0.8 >= 0.765
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.level(i, 0), want[static_cast<std::size_t>(i)]) << i;
}

TEST(RiskLevels, PathShareIsTheExactLengthInsideTheLevel) {
  // A 10 x 4 map of 2 m cells with a risky column band at i = 3..4 (x in [6, 10) m).
  FitnessMap p({10, 4, 2.0, {}}, 1.0);
  for (int j = 0; j < 4; ++j) {
    p(3, j) = 0.1;
    p(4, j) = 0.1;
  }
  const std::vector<double> fractions{0.9};
  const RiskLevels r = risk_levels(p, fractions);
  // A straight path from x = 1 to x = 19 at y = 3: 4 m of its 18 m in the band.
  const std::vector<Vec2> path{{1.0, 3.0}, {19.0, 3.0}};
  EXPECT_NEAR(path_share(r, path)[0], 4.0 / 18.0, 1e-14);
  // A diagonal from (0, 0) to (20, 8): the band spans x in [6, 10), 4/20 of its length.
  const std::vector<Vec2> diag{{0.0, 0.0}, {20.0, 8.0}};
  EXPECT_NEAR(path_share(r, diag)[0], 0.2, 1e-14);
  EXPECT_DOUBLE_EQ(r.area_share[0], 0.2);
  const std::vector<Vec2> outside{{1.0, 1.0}, {30.0, 1.0}};
  EXPECT_THROW(path_share(r, outside), Error);
}

TEST(RiskLevels, RefusesBadLevelsAndAllForbiddenMaps) {
  const FitnessMap p({2, 1, 1.0, {}}, std::vector<double>{0.5, 1.0});
  const std::vector<double> bad{1.2};
  EXPECT_THROW(risk_levels(p, bad), Error);
  const std::vector<double> none;
  EXPECT_THROW(risk_levels(p, none), Error);
  const FitnessMap walls({2, 1, 1.0, {}}, 0.0);
  const std::vector<double> ok{0.9};
  EXPECT_THROW(risk_levels(walls, ok), Error);
}

}  // namespace
}  // namespace ghpf::maptools
