// SPDX-License-Identifier: Apache-2.0
// The renderer's raster primitives: coverage must integrate to the shape's area, so lines have
// the width asked for and nothing is painted twice.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "render/arrow.hpp"
#include "render/canvas.hpp"
#include "render/colormap.hpp"
#include "render/disc.hpp"
#include "render/line.hpp"
#include "render/mask.hpp"
#include "render/picture_frame.hpp"

namespace ghpf::render::detail {
namespace {

double total(const Mask& m) {
  double sum = 0.0;
  for (int y = m.y0(); y < m.y1(); ++y) {
    for (int x = m.x0(); x < m.x1(); ++x) sum += m.at(x, y);
  }
  return sum;
}

double column_total(const Mask& m, int x) {
  double sum = 0.0;
  for (int y = m.y0(); y < m.y1(); ++y) sum += m.at(x, y);
  return sum;
}

TEST(RenderRaster, HorizontalLineCoversExactlyItsWidthInEachColumn) {
  const Canvas canvas(40, 20);
  for (const double width : {1.0, 1.5, 2.0, 3.2}) {
    for (const double y : {10.0, 10.3, 10.5}) {
      const std::vector<Vec2> points{{5.0, y}, {35.0, y}};
      const Mask m = polyline_mask(canvas, points, width);
      EXPECT_NEAR(column_total(m, 20), width, 1e-6) << width << " at y " << y;
    }
  }
}

TEST(RenderRaster, LineOnPixelBoundaryFillsTheTwoRowsBeside) {
  const Canvas canvas(20, 10);
  const std::vector<Vec2> points{{2.0, 5.0}, {18.0, 5.0}};
  const Mask m = polyline_mask(canvas, points, 2.0);
  EXPECT_FLOAT_EQ(m.at(10, 4), 1.0f);
  EXPECT_FLOAT_EQ(m.at(10, 5), 1.0f);
  EXPECT_FLOAT_EQ(m.at(10, 3), 0.0f);
  EXPECT_FLOAT_EQ(m.at(10, 6), 0.0f);
}

TEST(RenderRaster, DiagonalLineAreaIsLengthTimesWidthPlusCaps) {
  const Canvas canvas(100, 100);
  const Vec2 a{10.2, 15.7};
  const Vec2 b{80.9, 60.1};
  const double width = 3.0;
  const std::vector<Vec2> points{a, b};
  const double area = norm(b - a) * width + std::numbers::pi * 0.25 * width * width;
  EXPECT_NEAR(total(polyline_mask(canvas, points, width)), area, 0.03 * area);
}

TEST(RenderRaster, TranslucentPolylineIsPaintedOnceAtItsJoints) {
  // Many collinear points: if each segment blended on its own the joints would be darker.
  Canvas canvas(60, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 60; ++x) canvas.set(x, y, {1.0f, 1.0f, 1.0f});
  }
  std::vector<Vec2> points;
  for (int k = 0; k <= 50; ++k) points.push_back({5.0 + k, 5.0});
  paint(canvas, polyline_mask(canvas, points, 2.0), {0.0f, 0.0f, 0.0f}, 0.5f);
  for (int x = 8; x < 52; ++x) EXPECT_FLOAT_EQ(canvas.get(x, 4).r, 0.5f) << x;
}

TEST(RenderRaster, NonFinitePointsBreakTheLine) {
  const Canvas canvas(40, 20);
  const double nan = std::nan("");
  const std::vector<Vec2> points{{5.0, 10.0}, {15.0, 10.0}, {nan, nan}, {25.0, 10.0}, {35.0, 10.0}};
  const Mask m = polyline_mask(canvas, points, 2.0);
  EXPECT_GT(m.at(10, 9), 0.9f);
  EXPECT_FLOAT_EQ(m.at(20, 9), 0.0f);  // no segment across the gap
  EXPECT_GT(m.at(30, 9), 0.9f);
}

TEST(RenderRaster, FarOffPointsAreClippedNotOverflowed) {
  // A path point far outside the picture (a bad pose, or a huge map zoomed) must only clip.
  const Canvas canvas(40, 20);
  const std::vector<Vec2> points{{5.0, 10.0}, {1e15, 10.0}};
  const Mask m = polyline_mask(canvas, points, 2.0);
  EXPECT_EQ(m.x1(), 40);
  EXPECT_NEAR(column_total(m, 30), 2.0, 1e-6);
  Mask t(canvas, {0.0, 0.0}, {39.0, 19.0});
  add_triangle(t, {-1e12, -1e12}, {1e12, -1e12}, {0.0, 1e12});
  EXPECT_GT(t.at(20, 10), 0.0f);
}

TEST(RenderRaster, DiscAreaIsPiRSquared) {
  const Canvas canvas(40, 40);
  for (const double r : {3.0, 6.5, 12.0}) {
    const double area = std::numbers::pi * r * r;
    EXPECT_NEAR(total(disc_mask(canvas, {20.3, 19.8}, r)), area, 0.03 * area) << r;
  }
}

TEST(RenderRaster, RingAreaIsTheAnnulus) {
  const Canvas canvas(40, 40);
  const double area = std::numbers::pi * (10.0 * 10.0 - 6.0 * 6.0);
  const Mask m = ring_mask(canvas, {20.0, 20.0}, 6.0, 10.0);
  EXPECT_NEAR(total(m), area, 0.03 * area);
  EXPECT_FLOAT_EQ(m.at(20, 20), 0.0f);  // the hole
}

TEST(RenderRaster, ShapesAreClippedToTheCanvas) {
  const Canvas canvas(10, 10);
  const Mask m = disc_mask(canvas, {-50.0, 5.0}, 4.0);
  EXPECT_TRUE(m.empty());
  const Mask edge = disc_mask(canvas, {0.0, 5.0}, 4.0);
  EXPECT_EQ(edge.x0(), 0);
  EXPECT_GT(total(edge), 0.0);
}

TEST(RenderRaster, TriangleAreaAndArrowExtent) {
  const Canvas canvas(40, 40);
  Mask m(canvas, {0.0, 0.0}, {39.0, 39.0});
  add_triangle(m, {5.0, 5.0}, {35.0, 5.0}, {5.0, 35.0});
  EXPECT_NEAR(total(m), 450.0, 0.03 * 450.0);
  const Mask arrow = arrow_mask(canvas, {20.0, 30.0}, {20.0, 10.0}, 1.5, 6.0);
  EXPECT_GT(arrow.at(20, 11), 0.5f);  // near the tip
  EXPECT_GT(arrow.at(20, 28), 0.5f);  // near the tail
  EXPECT_FLOAT_EQ(arrow.at(20, 7), 0.0f);
  EXPECT_GT(arrow.at(17, 15), 0.3f);        // the head is wider than the shaft ...
  EXPECT_FLOAT_EQ(arrow.at(17, 25), 0.0f);  // ... which is thin
}

TEST(RenderRaster, BlendAndQuantise) {
  Canvas canvas(2, 1);
  canvas.blend(0, 0, {1.0f, 1.0f, 1.0f}, 0.5f);
  canvas.blend(1, 0, {1.0f, 0.0f, 0.0f}, 2.0f);  // opacity is capped at 1
  canvas.blend(5, 5, {1.0f, 1.0f, 1.0f}, 1.0f);  // outside: ignored
  const render::RgbImage image = canvas.to_image();
  EXPECT_EQ(image.rgb, (std::vector<std::uint8_t>{128, 128, 128, 255, 0, 0}));
}

TEST(RenderColormap, ViridisEndsAndRisingLightness) {
  const Rgb lo = viridis(0.0);
  const Rgb hi = viridis(1.0);
  EXPECT_NEAR(lo.r * 255.0f, 0x44, 0.01);
  EXPECT_NEAR(lo.b * 255.0f, 0x54, 0.01);
  EXPECT_NEAR(hi.r * 255.0f, 0xfd, 0.01);
  EXPECT_NEAR(hi.g * 255.0f, 0xe7, 0.01);
  EXPECT_NEAR(viridis(std::nan("")).r, lo.r, 1e-6);
  double previous = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const Rgb c = viridis(k / 100.0);
    const double lum = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(lum, previous) << k;
    previous = lum;
  }
}

TEST(RenderPictureFrame, WorldToPixelIsExactAndInvertible) {
  GridGeometry g;
  g.nx = 30;
  g.ny = 20;
  g.resolution = 0.25;
  g.origin = {-3.0, 1.0};
  const PictureFrame frame(g, 300);  // 10 px per cell
  EXPECT_EQ(frame.width(), 300);
  EXPECT_EQ(frame.height(), 200);
  const Vec2 p = frame.world_to_pixel({-3.0 + 0.25 * 4.5, 1.0 + 0.25 * 17.25});
  EXPECT_DOUBLE_EQ(p.x, 45.0);
  EXPECT_DOUBLE_EQ(p.y, (20 - 17.25) * 10.0);
  const Vec2 back = frame.pixel_to_grid(p);
  EXPECT_DOUBLE_EQ(back.x, 4.5);
  EXPECT_DOUBLE_EQ(back.y, 17.25);
  // North-west corner of the map is the picture's origin.
  const Vec2 nw = frame.world_to_pixel({-3.0, 1.0 + 0.25 * 20});
  EXPECT_DOUBLE_EQ(nw.x, 0.0);
  EXPECT_DOUBLE_EQ(nw.y, 0.0);
}

TEST(RenderPictureFrame, DownsampledFootprintsTileTheMap) {
  GridGeometry g;
  g.nx = 1000;
  g.ny = 700;
  const PictureFrame frame(g, 300);
  double covered = 0.0;
  for (int x = 0; x < frame.width(); ++x) {
    for (const Overlap& o : frame.column(x)) covered += o.weight;
  }
  EXPECT_NEAR(covered, 1000.0, 1e-9);
  covered = 0.0;
  for (int y = 0; y < frame.height(); ++y) {
    for (const Overlap& o : frame.row(y)) covered += o.weight;
  }
  EXPECT_NEAR(covered, 700.0, 1e-6);
  // Row 0 of the picture holds the north cells: 700 - 1 / 0.3 = 696.67 up to the edge.
  EXPECT_EQ(frame.row(0).front().cell, 696);
  EXPECT_EQ(frame.row(0).back().cell, 699);
}

}  // namespace
}  // namespace ghpf::render::detail
