// SPDX-License-Identifier: Apache-2.0
#include "ghpf/render/plan_picture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "ghpf/error.hpp"
#include "render/scenes.hpp"

namespace ghpf::render {
namespace {

using test::geometry;
using test::make_map;
using test::make_potential;
using test::Pixel;
using test::pixel;

const Pixel kWhite{255, 255, 255};
const Pixel kBlack{0, 0, 0};

PictureOptions plain(int max_side) {
  PictureOptions o;
  o.max_side_px = max_side;
  o.arrows = false;
  o.contour_count = 0;
  return o;
}

render::RgbImage draw_map(const FitnessMap& map, int max_side) {
  PlanScene scene;
  scene.fitness = &map;
  return draw_plan(scene, plain(max_side));
}

double mean_brightness(const render::RgbImage& image) {
  const double sum = std::accumulate(image.rgb.begin(), image.rgb.end(), 0.0);
  return sum / static_cast<double>(image.rgb.size());
}

// --- size ---------------------------------------------------------------------------------

struct SizeCase {
  int nx, ny, max_side, width, height;
};

class RenderPictureSize : public ::testing::TestWithParam<SizeCase> {};

TEST_P(RenderPictureSize, LongestSideIsMaxSideAndCellsStaySquare) {
  const SizeCase c = GetParam();
  const FitnessMap map = make_map(geometry(c.nx, c.ny), [](int, int) { return 1.0; });
  const render::RgbImage image = draw_map(map, c.max_side);
  EXPECT_EQ(image.width, c.width);
  EXPECT_EQ(image.height, c.height);
  EXPECT_EQ(image.rgb.size(), static_cast<std::size_t>(c.width) * c.height * 3);
}

INSTANTIATE_TEST_SUITE_P(SmallLargeNonSquare, RenderPictureSize,
                         ::testing::Values(SizeCase{10, 10, 100, 100, 100},  // scaled up x10
                                           SizeCase{20, 10, 100, 100, 50},   // wide
                                           SizeCase{10, 20, 100, 50, 100},   // tall
                                           SizeCase{3, 7, 100, 43, 100},     // 14.29 px per cell
                                           SizeCase{2000, 1000, 500, 500, 250},  // scaled down
                                           SizeCase{1000, 3000, 1024, 341, 1024},
                                           SizeCase{1, 1, 64, 64, 64}),
                         [](const ::testing::TestParamInfo<SizeCase>& info) {
                           const SizeCase& c = info.param;
                           return std::to_string(c.nx) + "x" + std::to_string(c.ny) + "To" +
                                  std::to_string(c.max_side);
                         });

// --- orientation --------------------------------------------------------------------------

TEST(RenderPlanPicture, NorthWestCellAppearsTopLeft) {
  const int n = 4;
  const FitnessMap map =
      make_map(geometry(n, n), [&](int i, int j) { return i == 0 && j == n - 1 ? 1.0 : 0.0; });
  const render::RgbImage image = draw_map(map, 40);  // 10 px per cell
  // The whole 10 x 10 block at the top-left is white and nothing else is: crisp, not blurred.
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      EXPECT_EQ(pixel(image, x, y), (x < 10 && y < 10) ? kWhite : kBlack) << x << "," << y;
    }
  }
}

// --- world -> pixel mapping ---------------------------------------------------------------

// Redness-weighted centre of the pixels along a column (or row): where the path's core lies.
double red_centre(const render::RgbImage& image, int fixed, bool along_column) {
  double sum = 0.0;
  double weight = 0.0;
  const int n = along_column ? image.height : image.width;
  for (int k = 0; k < n; ++k) {
    const Pixel p = along_column ? pixel(image, fixed, k) : pixel(image, k, fixed);
    const double red = std::max(0, p.r - p.g);
    sum += red * (k + 0.5);
    weight += red;
  }
  return weight > 0.0 ? sum / weight : -1.0;
}

TEST(RenderPlanPicture, PathLandsWhereTheWorldToPixelMappingSays) {
  const GridGeometry g = geometry(50, 40, 0.1, {-2.0, 3.0});
  const FitnessMap map = make_map(g, [](int, int) { return 1.0; });
  for (const int max_side : {500, 333}) {  // an integer and a fractional scale
    const double scale = max_side / 50.0;
    const Vec2 a{-1.5, 4.234};  // horizontal leg at y = 4.234, then vertical at x = 0.345
    const Vec2 b{0.345, 4.234};
    const Vec2 c{0.345, 6.5};
    PlanScene scene;
    scene.fitness = &map;
    scene.paths = {{a, b, c}};
    const render::RgbImage image = draw_plan(scene, plain(max_side));

    const double py = (g.ny - (a.y - g.origin.y) / g.resolution) * scale;
    const double px = (b.x - g.origin.x) / g.resolution * scale;
    const int column = static_cast<int>((-1.0 - g.origin.x) / g.resolution * scale);
    const int row = static_cast<int>((g.ny - (5.5 - g.origin.y) / g.resolution) * scale);
    EXPECT_NEAR(red_centre(image, column, true), py, 0.25) << "max_side " << max_side;
    EXPECT_NEAR(red_centre(image, row, false), px, 0.25) << "max_side " << max_side;
    EXPECT_GT(pixel(image, column, static_cast<int>(py)).r, 200);
    EXPECT_EQ(pixel(image, column, static_cast<int>(py) + 20), kWhite);
  }
}

// --- potential colour ---------------------------------------------------------------------

TEST(RenderPlanPicture, ForbiddenCellsStayBlackAndExcludedCellsStayGrey) {
  // A 40 x 40 map: a P = 0 block in the west and P = 0.5 excluded cells in the north-east.
  // Arrows sit in columns 1, 4, ..., 22, so the arrows of column 22 point into the wall.
  const FitnessMap map = make_map(geometry(40, 40), [](int i, int j) {
    if (i < 22) return 0.0;
    return j >= 30 ? 0.5 : 1.0;
  });
  Potential pot = make_potential(map, [](int i, int) { return 1.0 - i / 40.0; });
  for (int j = 30; j < 40; ++j) {
    for (int i = 22; i < 40; ++i) pot.state(i, j) = CellState::kExcluded;
  }
  const Field<Vec2> policy(map.geometry(), Vec2{-1.0, 0.5});  // into the wall, even in it
  PlanScene scene;
  scene.fitness = &map;
  scene.potential = &pot;
  scene.policy = &policy;
  PictureOptions options;
  options.max_side_px = 400;  // 10 px per cell
  options.contour_count = 12;
  const render::RgbImage image = draw_plan(scene, options);

  // Right up to the wall's edge: arrows from admissible cells next to it are clipped there.
  for (int y = 0; y < 400; ++y) {
    for (int x = 0; x < 220; ++x) ASSERT_EQ(pixel(image, x, y), kBlack) << x << "," << y;
  }
  // Excluded cells: plain grey 128, no tint, contour or arrow.
  int grey = 0;
  int checked = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 220; x < 400; ++x) {
      ++checked;
      if (pixel(image, x, y) == (Pixel{128, 128, 128})) ++grey;
    }
  }
  EXPECT_EQ(grey, checked);
  // The admissible part is tinted: colour, not grey.
  const Pixel p = pixel(image, 305, 250);
  EXPECT_TRUE(p.r != p.g || p.g != p.b) << p.r << " " << p.g << " " << p.b;
}

TEST(RenderPlanPicture, TintCanBeSwitchedOff) {
  const FitnessMap map = make_map(geometry(8, 8), [](int, int) { return 1.0; });
  const Potential pot = make_potential(map, [](int i, int) { return i / 8.0; });
  PlanScene scene;
  scene.fitness = &map;
  scene.potential = &pot;
  PictureOptions options = plain(64);
  options.potential_colour = false;
  const render::RgbImage image = draw_plan(scene, options);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) ASSERT_EQ(pixel(image, x, y), kWhite);
  }
}

// --- contours -----------------------------------------------------------------------------

// Centres of the runs of pixels along row y that differ from the background colour.
std::vector<double> line_centres(const render::RgbImage& image, int y, Pixel background) {
  std::vector<double> centres;
  int first = -1;
  for (int x = 0; x <= image.width; ++x) {
    const bool marked = x < image.width && !(pixel(image, x, y) == background);
    if (marked && first < 0) first = x;
    if (!marked && first >= 0) {
      centres.push_back(0.5 * (first + x));
      first = -1;
    }
  }
  return centres;
}

TEST(RenderPlanPicture, ContoursAppearOnlyWhenRequestedAndAtTheirLevels) {
  // Untinted P = 0.5 gives a flat grey background; V falls linearly to the east.
  const int n = 64;
  const FitnessMap map = make_map(geometry(n, 16), [](int, int) { return 0.5; });
  const Potential pot = make_potential(map, [&](int i, int) { return 1.0 - (i + 0.5) / n; });
  PlanScene scene;
  scene.fitness = &map;
  scene.potential = &pot;
  PictureOptions options = plain(512);  // 8 px per cell: V = 1 - x / 512 between the centres
  options.potential_colour = false;
  const Pixel grey{128, 128, 128};

  options.contour_count = 0;
  EXPECT_TRUE(line_centres(draw_plan(scene, options), 60, grey).empty());
  for (const int levels : {3, 8}) {
    options.contour_count = levels;
    const std::vector<double> lines = line_centres(draw_plan(scene, options), 60, grey);
    ASSERT_EQ(lines.size(), static_cast<std::size_t>(levels));
    for (int k = 1; k <= levels; ++k) {
      // Level k is V = k / (levels + 1); lines are found west to east, i.e. falling V.
      const double expected_x = 512.0 * (1.0 - static_cast<double>(k) / (levels + 1));
      EXPECT_NEAR(lines[static_cast<std::size_t>(levels - k)], expected_x, 1.0) << k;
    }
  }
}

TEST(RenderPlanPicture, NoContoursWithoutAPotential) {
  const FitnessMap map = make_map(geometry(16, 16), [](int i, int) { return (i + 0.5) / 16.0; });
  PlanScene scene;
  scene.fitness = &map;
  PictureOptions options = plain(256);
  options.contour_count = 10;
  EXPECT_EQ(draw_plan(scene, options).rgb, draw_map(map, 256).rgb);
}

// --- downsampling -------------------------------------------------------------------------

TEST(RenderPlanPicture, DownsamplingAveragesAFineCheckerboardToMidGrey) {
  // Nearest-neighbour sampling would turn this into all black or all white.
  const FitnessMap map =
      make_map(geometry(2000, 1000), [](int i, int j) { return (i + j) % 2 ? 1.0 : 0.0; });
  const render::RgbImage image = draw_map(map, 500);
  EXPECT_NEAR(mean_brightness(image), 127.5, 0.6);
  for (const std::uint8_t v : image.rgb) ASSERT_TRUE(v == 127 || v == 128) << int{v};
}

TEST(RenderPlanPicture, DownsamplingKeepsTheMeanBrightnessAtAFractionalScale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const FitnessMap map = make_map(geometry(1500, 900), [&](int i, int j) {
    return std::clamp(0.5 + 0.4 * std::sin(i / 37.0) * std::cos(j / 23.0) + 0.1 * u(rng) - 0.05,
                      0.0, 1.0);
  });
  const double expected = 255.0 * std::accumulate(map.storage().begin(), map.storage().end(), 0.0) /
                          static_cast<double>(map.size());
  const render::RgbImage image = draw_map(map, 1024);
  EXPECT_EQ(image.width, 1024);
  EXPECT_NEAR(mean_brightness(image), expected, 0.5);
}

// --- arrows -------------------------------------------------------------------------------

// Ink of the arrow drawn on a white map: darkness-weighted centre and total darkness.
struct Ink {
  double x = 0.0, y = 0.0, total = 0.0;
};
Ink ink(const render::RgbImage& image) {
  Ink out;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double dark = 255.0 - pixel(image, x, y).g;
      out.x += dark * (x + 0.5);
      out.y += dark * (y + 0.5);
      out.total += dark;
    }
  }
  if (out.total > 0.0) {
    out.x /= out.total;
    out.y /= out.total;
  }
  return out;
}

render::RgbImage draw_policy(const FitnessMap& map, const Field<Vec2>& policy) {
  PlanScene scene;
  scene.fitness = &map;
  scene.policy = &policy;
  PictureOptions options = plain(40);  // 10 px per cell: one arrow, at cell (1, 2)
  options.arrows = true;
  options.arrow_spacing_px = 28;
  return draw_plan(scene, options);
}

TEST(RenderPlanPicture, ZeroPolicyVectorsDrawNoArrow) {
  const FitnessMap map = make_map(geometry(4, 4), [](int, int) { return 1.0; });
  const Field<Vec2> policy(map.geometry(), Vec2{0.0, 0.0});
  EXPECT_EQ(ink(draw_policy(map, policy)).total, 0.0);
}

TEST(RenderPlanPicture, ArrowsPointAlongThePolicyNorthUp) {
  const FitnessMap map = make_map(geometry(4, 4), [](int, int) { return 1.0; });
  const Vec2 centre{15.0, 15.0};  // cell (1, 2) is the second column, second row from the top
  const Ink north = ink(draw_policy(map, Field<Vec2>(map.geometry(), Vec2{0.0, 3.0})));
  ASSERT_GT(north.total, 0.0);
  EXPECT_NEAR(north.x, centre.x, 0.3);
  EXPECT_LT(north.y, centre.y - 0.5);  // the head carries more ink than the tail
  const Ink east = ink(draw_policy(map, Field<Vec2>(map.geometry(), Vec2{0.01, 0.0})));
  EXPECT_GT(east.x, centre.x + 0.5);
  EXPECT_NEAR(east.y, centre.y, 0.3);
  // Direction only: a long and a short vector draw the same arrow.
  const Ink long_north = ink(draw_policy(map, Field<Vec2>(map.geometry(), Vec2{0.0, 300.0})));
  EXPECT_DOUBLE_EQ(long_north.total, north.total);
}

TEST(RenderPlanPicture, NoArrowsInForbiddenCellsWithoutAPotential) {
  const FitnessMap map = make_map(geometry(4, 4), [](int, int) { return 0.0; });
  const Field<Vec2> policy(map.geometry(), Vec2{1.0, 0.0});
  const render::RgbImage image = draw_policy(map, policy);
  for (const std::uint8_t v : image.rgb) ASSERT_EQ(v, 0);
}

// --- markers ------------------------------------------------------------------------------

TEST(RenderPlanPicture, StartAndGoalMarkersSitAtTheirPoints) {
  const GridGeometry g = geometry(30, 20, 0.5, {10.0, -5.0});
  const FitnessMap map = make_map(g, [](int, int) { return 0.7; });
  const Potential pot = make_potential(map, [](int i, int) { return 1.0 - i / 30.0; });
  const Vec2 start{11.3, 3.1};
  const Vec2 goal{23.2, -2.4};
  PlanScene scene;
  scene.fitness = &map;
  scene.potential = &pot;
  scene.paths = {{start, {15.0, 0.0}, goal}};
  scene.starts = {start};
  scene.goals = {goal};
  PictureOptions options;
  options.max_side_px = 600;  // 20 px per cell
  const render::RgbImage image = draw_plan(scene, options);
  const auto at = [&](Vec2 w) {
    return pixel(image, static_cast<int>((w.x - g.origin.x) / g.resolution * 20),
                 static_cast<int>((g.ny - (w.y - g.origin.y) / g.resolution) * 20));
  };
  EXPECT_EQ(at(start), (Pixel{40, 210, 70}));  // green, over the path's end
  EXPECT_EQ(at(goal), (Pixel{235, 40, 235}));  // magenta bullseye centre
}

// --- errors -------------------------------------------------------------------------------

TEST(RenderPlanPicture, RejectsMissingMapBadOptionsAndMismatchedGrids) {
  const auto code_of = [](const PlanScene& scene, const PictureOptions& options) {
    try {
      draw_plan(scene, options);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::kInternal;
  };
  EXPECT_EQ(code_of(PlanScene{}, {}), ErrorCode::kUsage);

  const FitnessMap map = make_map(geometry(8, 8), [](int, int) { return 1.0; });
  PlanScene scene;
  scene.fitness = &map;
  PictureOptions bad;
  bad.max_side_px = 0;
  EXPECT_EQ(code_of(scene, bad), ErrorCode::kUsage);
  bad = {};
  bad.contour_count = -1;
  EXPECT_EQ(code_of(scene, bad), ErrorCode::kUsage);

  const Field<Vec2> policy(geometry(8, 9), Vec2{});
  scene.policy = &policy;
  EXPECT_EQ(code_of(scene, {}), ErrorCode::kUsage);
  scene.policy = nullptr;
  const FitnessMap other = make_map(geometry(9, 8), [](int, int) { return 1.0; });
  const Potential pot = make_potential(other, [](int, int) { return 0.5; });
  scene.potential = &pot;
  EXPECT_EQ(code_of(scene, {}), ErrorCode::kUsage);
}

}  // namespace
}  // namespace ghpf::render
