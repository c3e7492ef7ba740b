// SPDX-License-Identifier: Apache-2.0
// Products of layers, binary quantisation, and unknown cells on output.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/maptools/combine.hpp"
#include "ghpf/maptools/quantise.hpp"

namespace ghpf::maptools {
namespace {

const GridGeometry kGrid{3, 2, 0.5, {1.0, -2.0}};

TEST(Product, CellWiseProductOfIndependentLayers) {
  const Layer a(kGrid, std::vector<double>{1.0, 0.5, 0.2, 0.0, 0.9, kUnknown});
  const Layer b(kGrid, std::vector<double>{0.3, 0.5, 1.0, 0.7, 0.9, 1.0});
  const Layer c(kGrid, std::vector<double>{1.0, 0.1, 0.5, 1.0, 0.5, 1.0});
  const std::vector<Layer> layers{a, b, c};
  const std::vector<std::string> names{"a", "b", "c"};
  const Layer p = product(layers, names);
  EXPECT_DOUBLE_EQ(p(0, 0), 0.3);
  EXPECT_DOUBLE_EQ(p(1, 0), 0.025);
  EXPECT_DOUBLE_EQ(p(2, 0), 0.1);
  EXPECT_EQ(p(0, 1), 0.0);  // forbidden in one layer: forbidden
  EXPECT_DOUBLE_EQ(p(1, 1), 0.405);
  EXPECT_TRUE(is_unknown(p(2, 1)));  // unknown in one layer: unknown
  EXPECT_EQ(p.geometry().origin, kGrid.origin);
}

TEST(Product, RefusesLayersOnDifferentGrids) {
  GridGeometry other = kGrid;
  other.resolution = 0.25;
  const std::vector<Layer> layers{Layer(kGrid, 1.0), Layer(other, 1.0)};
  const std::vector<std::string> names{"first.npy", "second.npy"};
  try {
    product(layers, names);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
    EXPECT_NE(std::string(e.what()).find("second.npy"), std::string::npos);
  }
}

TEST(Quantise, ThresholdIsInclusive) {
  const Layer l(kGrid, std::vector<double>{0.0, 0.49999, 0.5, 0.50001, 1.0, kUnknown});
  const Layer q = binary_quantise(l, 0.5);
  const std::vector<double> want{0.0, 0.0, 1.0, 1.0, 1.0};
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_EQ(q.storage()[k], want[k]) << k;
  EXPECT_TRUE(is_unknown(q.storage()[5]));
  EXPECT_EQ(binary_quantise(l, 1.0).storage()[3], 0.0);
  EXPECT_EQ(binary_quantise(l, 1.0).storage()[4], 1.0);
  EXPECT_THROW(binary_quantise(l, 0.0), Error);
  EXPECT_THROW(binary_quantise(l, 1.5), Error);
}

TEST(FillUnknown, GivesUnknownCellsThePAskedForThenValidates) {
  const Layer l(kGrid, std::vector<double>{1.0, kUnknown, 0.2, 0.0, 0.9, kUnknown});
  const FitnessMap p = fill_unknown(l, 0.25, "test");
  EXPECT_EQ(p(1, 0), 0.25);
  EXPECT_EQ(p(2, 1), 0.25);
  EXPECT_EQ(p(2, 0), 0.2);
  EXPECT_THROW(fill_unknown(l, 1.5, "test"), Error);
  const Layer bad(kGrid, std::vector<double>{1.0, 2.0, 0.2, 0.0, 0.9, 0.1});
  EXPECT_THROW(fill_unknown(bad, 0.5, "test"), Error);
}

}  // namespace
}  // namespace ghpf::maptools
