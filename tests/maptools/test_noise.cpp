// SPDX-License-Identifier: Apache-2.0
// White noise: range, moments, whiteness and reproducibility from a seed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ghpf/error.hpp"
#include "ghpf/maptools/noise.hpp"

namespace ghpf::maptools {
namespace {

// 200 x 150 cells: enough samples for the moment tests below.
const GridGeometry kNoiseGrid{200, 150, 1.0, {}};

TEST(WhiteNoise, UniformMomentsWithinFourSigma) {
  const double lo = 0.1, hi = 0.9;
  const FitnessMap p = white_noise(kNoiseGrid, 42, lo, hi);
  const double n = static_cast<double>(p.size());
  double mean = 0.0;
  for (const double v : p.storage()) {
    ASSERT_GT(v, lo);
    ASSERT_LT(v, hi);
    mean += v;
  }
  mean /= n;
  double var = 0.0;
  for (const double v : p.storage()) var += (v - mean) * (v - mean);
  var /= n - 1;
  const double var_exact = (hi - lo) * (hi - lo) / 12.0;
  // Standard errors: of the mean sqrt(var/n); of the variance sqrt((mu4 - var^2)/n), mu4 of a
  // uniform = (hi-lo)^4/80.
  EXPECT_NEAR(mean, 0.5, 4.0 * std::sqrt(var_exact / n));
  const double mu4 = std::pow(hi - lo, 4) / 80.0;
  EXPECT_NEAR(var, var_exact, 4.0 * std::sqrt((mu4 - var_exact * var_exact) / n));
}

TEST(WhiteNoise, NeighboursAreUncorrelated) {
  const FitnessMap p = white_noise(kNoiseGrid, 7);
  double mean = 0.0;
  for (const double v : p.storage()) mean += v;
  mean /= static_cast<double>(p.size());
  double c0 = 0.0, cx = 0.0, cy = 0.0;
  int nx_pairs = 0, ny_pairs = 0;
  for (int j = 0; j < p.ny(); ++j) {
    for (int i = 0; i < p.nx(); ++i) {
      const double a = p(i, j) - mean;
      c0 += a * a;
      if (i + 1 < p.nx()) {
        cx += a * (p(i + 1, j) - mean);
        ++nx_pairs;
      }
      if (j + 1 < p.ny()) {
        cy += a * (p(i, j + 1) - mean);
        ++ny_pairs;
      }
    }
  }
  c0 /= static_cast<double>(p.size());
  // Lag-1 correlations of white noise: 0 with standard error 1/sqrt(pairs).
  EXPECT_NEAR(cx / nx_pairs / c0, 0.0, 4.0 / std::sqrt(nx_pairs));
  EXPECT_NEAR(cy / ny_pairs / c0, 0.0, 4.0 / std::sqrt(ny_pairs));
}

TEST(WhiteNoise, SameSeedSameMapOtherSeedOtherMap) {
  const GridGeometry g{30, 20, 0.5, {}};
  const FitnessMap a = white_noise(g, 123);
  const FitnessMap b = white_noise(g, 123);
  const FitnessMap c = white_noise(g, 124);
  EXPECT_EQ(a.storage(), b.storage());
  int same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a.storage()[k] == c.storage()[k];
  EXPECT_EQ(same, 0);
  // Pinned to the standard's mt19937_64: its 10000th output from the default seed 5489 is
  // 9981545732273789042 (N4860 [rand.predef]); so the first cell for seed 5489 is fixed too.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ull);
  const FitnessMap d = white_noise({1, 1, 1.0, {}}, 5489);
  std::mt19937_64 e2(5489);
  EXPECT_EQ(d(0, 0), (static_cast<double>(e2() >> 11) + 0.5) * 0x1p-53);
}

TEST(WhiteNoise, RefusesABadRange) {
  EXPECT_THROW(white_noise(kNoiseGrid, 1, 0.5, 0.5), Error);
  EXPECT_THROW(white_noise(kNoiseGrid, 1, -0.1, 0.5), Error);
  EXPECT_THROW(white_noise(kNoiseGrid, 1, 0.2, 1.1), Error);
}

}  // namespace
}  // namespace ghpf::maptools
