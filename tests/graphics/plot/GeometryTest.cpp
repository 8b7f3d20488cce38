// A known line lands on the pixels the panel's data-to-page map says, and the frame agrees.
#include <gtest/gtest.h>

#include <cmath>

#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/plot/Style.h"
#include "graphics/raster/Png.h"

namespace spacearm::graphics::plot {
namespace {

using graphics::raster::decodePng;
using graphics::raster::Image;
using graphics::raster::Rgba8;

constexpr double kScale = 2.0;

Figure diagonal() {
  Figure f;
  f.width = 400;
  Panel p;
  p.height = 300;
  p.x.min = 0.0, p.x.max = 1.0, p.y.min = 0.0, p.y.max = 1.0;
  p.x.grid = p.y.grid = false;
  p.lines.push_back({"", {0.0, 1.0}, {0.0, 1.0}, okabe_ito::black, Dash::Solid, 1.0});
  p.points.push_back({"", {0.25}, {0.75}, okabe_ito::vermillion, MarkerShape::Square, 8.0});
  f.panels.push_back(p);
  return f;
}

bool dark(Rgba8 c) {
  return c.r < 110 && c.g < 110 && c.b < 110;
}
bool white(Rgba8 c) {
  return c.r > 245 && c.g > 245 && c.b > 245;
}

// From an inside pixel, walk in (dx, dy) until a dark pixel: the frame (or the line).
int walkToDark(const Image& img, int x, int y, int dx, int dy) {
  while (x >= 0 && y >= 0 && x < img.width() && y < img.height()) {
    if (dark(img.at(x, y))) return dx != 0 ? x : y;
    x += dx, y += dy;
  }
  return -1;
}

class Geometry : public ::testing::Test {
 protected:
  Fonts fonts;
  Figure fig = diagonal();
  FigureLayout layout = layoutFigure(fig, fonts);
  const PanelLayout& pl = layout.panels.at(0);
};

TEST_F(Geometry, MapSendsTheAxisRangeToThePlotEdges) {
  EXPECT_DOUBLE_EQ(pl.x(0.0), pl.plot.x);
  EXPECT_DOUBLE_EQ(pl.x(1.0), pl.plot.right());
  EXPECT_DOUBLE_EQ(pl.y(0.0), pl.plot.bottom());
  EXPECT_DOUBLE_EQ(pl.y(1.0), pl.plot.y);
  EXPECT_DOUBLE_EQ(pl.x.inverse(pl.x(0.3)), 0.3);
  EXPECT_GT(pl.plot.w, 250.0);
  EXPECT_GT(pl.plot.h, 200.0);
  EXPECT_EQ(layout.width, 400.0);
  EXPECT_EQ(layout.height, style::kPad + 300.0);  // no title: top padding and one slot
}

void checkDiagonal(const Image& img, const PanelLayout& pl) {
  ASSERT_EQ(img.width(), 800);
  ASSERT_EQ(img.height(), static_cast<int>(kScale * (style::kPad + 300.0)));
  // The frame found by walking out from points well off the line, without the map.
  const int bx = static_cast<int>(kScale * pl.x(0.75)), by = static_cast<int>(kScale * pl.y(0.25));
  const int ax = static_cast<int>(kScale * pl.x(0.25)), ay = static_cast<int>(kScale * pl.y(0.6));
  ASSERT_TRUE(white(img.at(bx, by)));
  ASSERT_TRUE(white(img.at(ax, ay)));
  const int right = walkToDark(img, bx, by, 1, 0), bottom = walkToDark(img, bx, by, 0, 1);
  const int left = walkToDark(img, ax, ay, -1, 0), top = walkToDark(img, ax, ay, 0, -1);
  ASSERT_GT(right, 0);
  ASSERT_GT(bottom, 0);
  ASSERT_GT(left, 0);
  ASSERT_GT(top, 0);
  // The frame line (0.9 pt = 1.8 px) is centred on the plot edge: its first dark pixel
  // is within 1.5 px of the mapped edge.
  EXPECT_NEAR(right, kScale * pl.plot.right(), 1.5);
  EXPECT_NEAR(left, kScale * pl.plot.x, 1.5);
  EXPECT_NEAR(bottom, kScale * pl.plot.bottom(), 1.5);
  EXPECT_NEAR(top, kScale * pl.plot.y, 1.5);

  for (int k = 1; k < 20; ++k) {
    const double t = k / 20.0;
    // Expected from the frame found in the image alone: (t, t) between its corners.
    const double ex = left + t * (right - left), ey = bottom - t * (bottom - top);
    // ... and from the public map.
    const double mx = kScale * pl.x(t), my = kScale * pl.y(t);
    EXPECT_NEAR(ex, mx, 2.0);
    EXPECT_NEAR(ey, my, 2.0);
    const int px = static_cast<int>(mx), py = static_cast<int>(my);
    EXPECT_TRUE(dark(img.at(px, py))) << "t = " << t;
    // Off the line by 6 px across it: white.
    EXPECT_TRUE(white(img.at(px + 6, py))) << "t = " << t;
    EXPECT_TRUE(white(img.at(px, py + 6))) << "t = " << t;
  }
  // The point: its centre is vermillion (D55E00), 8 px away it is not.
  const int qx = static_cast<int>(kScale * pl.x(0.25)), qy = static_cast<int>(kScale * pl.y(0.75));
  const Rgba8 c = img.at(qx, qy);
  EXPECT_NEAR(c.r, 0xD5, 2);
  EXPECT_NEAR(c.g, 0x5E, 2);
  EXPECT_NEAR(c.b, 0x00, 2);
  EXPECT_TRUE(white(img.at(qx + 12, qy)));
}

TEST_F(Geometry, LineLandsOnExpectedPixelsOfTheImage) {
  checkDiagonal(renderImage(fig, fonts, kScale), pl);
}

TEST_F(Geometry, LineLandsOnExpectedPixelsOfThePng) {
  checkDiagonal(decodePng(renderPng(fig, fonts, kScale)), pl);
}

TEST_F(Geometry, AutomaticRangeHasAMarginAndTicksInside) {
  Figure f = diagonal();
  f.panels[0].x.min.reset(), f.panels[0].x.max.reset();
  f.panels[0].y.min.reset(), f.panels[0].y.max.reset();
  const FigureLayout l = layoutFigure(f, fonts);
  const auto& p = l.panels[0];
  EXPECT_NEAR(p.x_axis.min, -0.04, 1e-12);
  EXPECT_NEAR(p.x_axis.max, 1.04, 1e-12);
  ASSERT_GE(p.x_axis.ticks.values.size(), 2u);
  for (double v : p.x_axis.ticks.values) {
    EXPECT_GE(v, p.x_axis.min);
    EXPECT_LE(v, p.x_axis.max);
  }
}

// include_zero stretches an automatic range to 0 before the 4 % margin: data on [8, 157] span
// [-6.28, 163.28], the margin below 0 kept; a range that holds 0 already is left as it is.
TEST_F(Geometry, IncludeZeroStretchesTheRangeBeforeItsMargin) {
  Figure f = diagonal();
  Panel& p = f.panels[0];
  p.y.min.reset(), p.y.max.reset();
  p.lines[0].y = {8.0, 157.0};
  p.points.clear();
  p.y.include_zero = true;
  const FigureLayout l = layoutFigure(f, fonts);
  EXPECT_NEAR(l.panels[0].y_axis.min, -0.04 * 157.0, 1e-9);
  EXPECT_NEAR(l.panels[0].y_axis.max, 157.0 + 0.04 * 157.0, 1e-9);
  EXPECT_EQ(l.panels[0].y_axis.ticks.values.front(), 0.0);
  p.lines[0].y = {-3.0, 7.0};
  const FigureLayout m = layoutFigure(f, fonts);
  EXPECT_NEAR(m.panels[0].y_axis.min, -3.0 - 0.4, 1e-9);
  EXPECT_NEAR(m.panels[0].y_axis.max, 7.0 + 0.4, 1e-9);
}

TEST_F(Geometry, MalformedFiguresAreRejected) {
  Figure f = diagonal();
  f.panels[0].lines[0].y.push_back(2.0);
  EXPECT_THROW(layoutFigure(f, fonts), std::invalid_argument);
  Figure g = diagonal();
  g.panels[0].x.min = 2.0;  // above max
  EXPECT_THROW(layoutFigure(g, fonts), std::invalid_argument);
  Figure h;
  EXPECT_THROW(layoutFigure(h, fonts), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::graphics::plot
