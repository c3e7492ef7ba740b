// SPDX-License-Identifier: Apache-2.0
// The Gaussian blur against its analytic response, at the edges and around unknown cells.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "ghpf/error.hpp"
#include "ghpf/maptools/blur.hpp"

namespace ghpf::maptools {
namespace {

GridGeometry grid(int nx, int ny, double res = 1.0) {
  return {nx, ny, res, {0.0, 0.0}};
}

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

double sum(const Layer& l) {
  return std::accumulate(l.storage().begin(), l.storage().end(), 0.0);
}

TEST(GaussianWeights, SumToOneAndMatchTheCellIntegral) {
  const double s = 2.3;
  const std::vector<double> w = gaussian_weights(s);
  ASSERT_EQ(w.size(), 2u * 12u + 1u);  // R = ceil(5 * 2.3) = 12
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-15);
  for (int k = -12; k <= 12; ++k) {
    const double exact = normal_cdf((k + 0.5) / s) - normal_cdf((k - 0.5) / s);
    // Renormalising the 5-sigma truncation scales every weight by 1 + 6e-8.
    EXPECT_NEAR(w[static_cast<std::size_t>(k + 12)], exact, 1e-7 * exact + 1e-15) << k;
  }
  // Variance of a cell-integrated Gaussian: s^2 + 1/12 (the box adds its own).
  double var = 0.0;
  for (int k = -12; k <= 12; ++k) var += k * k * w[static_cast<std::size_t>(k + 12)];
  EXPECT_NEAR(var, s * s + 1.0 / 12.0, 1e-4);
}

TEST(GaussianBlur, ImpulseResponseIsTheSeparableCellIntegratedGaussian) {
  // A single cell of P = 1 in a map of zeros, far from the edges; sigma in metres, 0.5 m cells.
  const int n = 61, c = 30;
  const double res = 0.5, sigma = 1.7, s = sigma / res;
  Layer l(grid(n, n, res), 0.0);
  l(c, c) = 1.0;
  const Layer b = gaussian_blur(l, sigma);
  const auto w1 = [&](int k) { return normal_cdf((k + 0.5) / s) - normal_cdf((k - 0.5) / s); };
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double exact = w1(i - c) * w1(j - c);
      const int radius = 17;  // ceil(5 * 3.4): nothing is spread further
      if (std::abs(i - c) > radius || std::abs(j - c) > radius) {
        EXPECT_EQ(b(i, j), 0.0);
        EXPECT_LT(exact, 1e-6);
        continue;
      }
      worst = std::max(worst, std::abs(b(i, j) - exact) / exact);
    }
  }
  EXPECT_LT(worst, 2e-6);  // relative: the truncation at 5 sigma, renormalised, in each pass
  EXPECT_NEAR(sum(b), 1.0, 1e-13);
}

TEST(GaussianBlur, StepEdgeIsTheNormalCdfUpToTheMapEdge) {
  // P = 1 west of x0, 0 east of it: at a cell centre x the blur is Phi((x0 - x) / sigma)
  // exactly, even in the cells next to the map edge (the mirror image of a step is the step).
  const int nx = 40, ny = 5;
  const double res = 2.0, sigma = 5.0, x0 = 17 * res;
  Layer l(grid(nx, ny, res), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < 17; ++i) l(i, j) = 1.0;
  const Layer b = gaussian_blur(l, sigma);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * res;
      EXPECT_NEAR(b(i, j), normal_cdf((x0 - x) / sigma), 1e-6) << i << "," << j;
    }
  }
}

TEST(GaussianBlur, PreservesTheMeanAndConstantsAtTheEdges) {
  Layer l(grid(23, 17, 0.3));
  for (int j = 0; j < 17; ++j)
    for (int i = 0; i < 23; ++i) l(i, j) = 0.5 + 0.5 * std::sin(0.7 * i + 1.3 * j * j);
  for (const double sigma : {0.1, 0.9, 2.5, 40.0}) {  // 40 m: far wider than the map (folded)
    const Layer b = gaussian_blur(l, sigma);
    EXPECT_NEAR(sum(b), sum(l), 1e-11) << sigma;
  }
  Layer flat(grid(9, 4), 0.37);
  const Layer fb = gaussian_blur(flat, 1.5);  // named: iterating a temporary's storage dangles
  for (const double v : fb.storage()) EXPECT_NEAR(v, 0.37, 1e-15);
}

TEST(GaussianBlur, RepeatedBlursTendToTheUniformMean) {
  // Fig. 1: aging information spreads until the object could be anywhere.
  Layer l(grid(12, 8), 0.0);
  l(2, 3) = 1.0;
  const double mean = 1.0 / 96.0;
  Layer b = l;
  // The slowest mode (wavelength 24 cells) decays by exp(-sigma^2 k^2 / 2) = 0.29 per blur.
  for (int k = 0; k < 30; ++k) b = gaussian_blur(b, 6.0);
  for (const double v : b.storage()) EXPECT_NEAR(v, mean, 1e-6 * mean);
}

TEST(GaussianBlur, TwoBlursEqualOneOfTheCombinedWidth) {
  // The Gaussian semigroup: sigma1 then sigma2 = sqrt(sigma1^2 + sigma2^2), up to the cell box
  // counted twice (variance 1/12 cell^2 extra), small against sigma^2 here.
  Layer l(grid(80, 1 + 0), 0.0);
  l(40, 0) = 1.0;
  const Layer twice = gaussian_blur(gaussian_blur(l, 3.0), 4.0);
  const Layer once = gaussian_blur(l, std::sqrt(25.0 + 1.0 / 12.0));
  for (int i = 0; i < 80; ++i) EXPECT_NEAR(twice(i, 0), once(i, 0), 2e-5) << i;
}

TEST(GaussianBlur, UnknownCellsTakeTheirKnownSurroundings) {
  // A constant known map with holes: the holes fill with the constant and the known cells keep
  // it (an unknown value never leaks in); a fully unknown map stays unknown.
  Layer l(grid(15, 15), 0.8);
  l(7, 7) = kUnknown;
  l(0, 0) = kUnknown;
  l(14, 3) = kUnknown;
  const Layer b = gaussian_blur(l, 1.2);
  for (const double v : b.storage()) EXPECT_NEAR(v, 0.8, 1e-14);

  // Known cells of two values around a hole: the hole gets their Gaussian-weighted mean.
  Layer two(grid(3, 1), 0.0);
  two(0, 0) = 1.0;
  two(1, 0) = kUnknown;
  two(2, 0) = 0.0;
  EXPECT_NEAR(gaussian_blur(two, 0.8)(1, 0), 0.5, 1e-14);

  const Layer none = gaussian_blur(Layer(grid(4, 4), kUnknown), 1.0);
  for (const double v : none.storage()) EXPECT_TRUE(is_unknown(v));
}

TEST(GaussianBlur, RefusesABadSigma) {
  const Layer l(grid(4, 4), 1.0);
  for (const double sigma : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    EXPECT_THROW(gaussian_blur(l, sigma), Error) << sigma;
  }
}

}  // namespace
}  // namespace ghpf::maptools
