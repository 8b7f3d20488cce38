// Heat map cells show the colormap colour of their value; the colour bar spans min..max.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "graphics/plot/Colormap.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/raster/Png.h"

namespace spacearm::graphics::plot {
namespace {

using graphics::raster::decodePng;
using graphics::raster::Image;
using graphics::raster::Rgba8;

constexpr double kScale = 2.0;

// Published colours of matplotlib's viridis table (entries 0, 85, 128, 170, 255, the ones
// matplotlib takes for 0, 1/3, 1/2, 2/3, 1), written out here rather than taken from the code.
constexpr Rgba8 kV0{0x44, 0x01, 0x54, 255};
constexpr Rgba8 kV13{0x31, 0x68, 0x8E, 255};
constexpr Rgba8 kV12{0x21, 0x91, 0x8C, 255};
constexpr Rgba8 kV23{0x35, 0xB7, 0x79, 255};
constexpr Rgba8 kV1{0xFD, 0xE7, 0x25, 255};

void expectColor(Rgba8 got, Rgba8 want, const std::string& where) {
  EXPECT_NEAR(got.r, want.r, 1) << where;
  EXPECT_NEAR(got.g, want.g, 1) << where;
  EXPECT_NEAR(got.b, want.b, 1) << where;
}

Figure grid() {
  // 4 x 2 cells on [0, 4] x [10, 12]: bottom row 0, 1/3, 2/3, 1 (in units of 3, offset 5),
  // top row reversed, so that row order and orientation both matter.
  Figure f;
  f.width = 500;
  Panel p;
  p.height = 300;
  HeatMap h;
  h.nx = 4, h.ny = 2;
  h.x0 = 0, h.x1 = 4, h.y0 = 10, h.y1 = 12;
  h.values = {5, 6, 7, 8, 8, 7, 6, 5};
  h.colorbar_label = "value";
  h.grid_x = {2.0};  // one rule line, away from the cell centres
  p.heatmap = h;
  f.panels.push_back(p);
  return f;
}

class HeatMapPanel : public ::testing::Test {
 protected:
  Fonts fonts;
  Figure fig = grid();
  FigureLayout layout = layoutFigure(fig, fonts);
  const PanelLayout& pl = layout.panels.at(0);
  Image img = decodePng(renderPng(fig, fonts, kScale));

  Rgba8 at(double x, double y) const {
    return img.at(static_cast<int>(kScale * x), static_cast<int>(kScale * y));
  }
};

TEST_F(HeatMapPanel, ColormapTableMatchesPublishedViridis) {
  const auto c = [](double t) {
    const Color k = colormapColor(Colormap::Viridis, t);
    return Rgba8{static_cast<std::uint8_t>(std::lround(k.r * 255)),
                 static_cast<std::uint8_t>(std::lround(k.g * 255)),
                 static_cast<std::uint8_t>(std::lround(k.b * 255)), 255};
  };
  EXPECT_EQ(c(0.0), kV0);
  EXPECT_EQ(c(1.0 / 3.0), kV13);
  EXPECT_EQ(c(0.5), kV12);
  EXPECT_EQ(c(2.0 / 3.0), kV23);
  EXPECT_EQ(c(1.0), kV1);
  EXPECT_EQ(c(-5.0), kV0);  // clamped
  EXPECT_EQ(c(7.0), kV1);
}

TEST_F(HeatMapPanel, MapFillsThePlotAreaWithTheGridExtent) {
  EXPECT_DOUBLE_EQ(pl.x(0.0), pl.plot.x);
  EXPECT_DOUBLE_EQ(pl.x(4.0), pl.plot.right());
  EXPECT_DOUBLE_EQ(pl.y(10.0), pl.plot.bottom());
  EXPECT_DOUBLE_EQ(pl.y(12.0), pl.plot.y);
}

TEST_F(HeatMapPanel, CellCentresShowTheirValuesColour) {
  const Rgba8 bottom[] = {kV0, kV13, kV23, kV1};
  for (int ix = 0; ix < 4; ++ix) {
    // Centres at x = ix + 0.5; y = 10.5 (bottom row) and 11.5 (top row). Off the rule line.
    const double cx = ix + 0.5;
    expectColor(at(pl.x(cx), pl.y(10.5)), bottom[ix], "bottom cell " + std::to_string(ix));
    expectColor(at(pl.x(cx), pl.y(11.5)), bottom[3 - ix], "top cell " + std::to_string(ix));
  }
}

TEST_F(HeatMapPanel, RuleGridLineIsDrawnOverTheMap) {
  // On the line at x = 2 the map is much lighter than 5 pt beside it (inside cell 1).
  const Rgba8 on = at(pl.x(2.0), pl.y(11.0)), off = at(pl.x(2.0) - 5.0, pl.y(11.0));
  EXPECT_GT(on.r + on.g + on.b, off.r + off.g + off.b + 150) << "a light line at x = 2";
}

TEST_F(HeatMapPanel, ColourBarSpansMinToMax) {
  ASSERT_TRUE(pl.colorbar.has_value());
  const Rect cb = *pl.colorbar;
  EXPECT_DOUBLE_EQ(pl.vmin, 5.0);
  EXPECT_DOUBLE_EQ(pl.vmax, 8.0);
  EXPECT_DOUBLE_EQ(pl.colorbar_map(5.0), cb.bottom());
  EXPECT_DOUBLE_EQ(pl.colorbar_map(8.0), cb.y);
  EXPECT_GT(cb.x, pl.plot.right());
  EXPECT_LE(cb.right(), layout.width);
  // In the image: walk down the bar's middle column; the coloured (saturated) pixels start at
  // its top and end at its bottom (within the frame's width), yellow at the top, purple at the
  // bottom (a few levels of tolerance: the end rows share pixels with the frame).
  const int col = static_cast<int>(kScale * (cb.x + cb.w / 2));
  const auto saturated = [](Rgba8 c) {
    return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 40;
  };
  int first = -1, last = -1;
  for (int y = 0; y < img.height(); ++y)
    if (saturated(img.at(col, y))) {
      if (first < 0) first = y;
      last = y;
    }
  EXPECT_NEAR(first, kScale * cb.y, 2.0);
  EXPECT_NEAR(last, kScale * cb.bottom(), 2.0);
  const Rgba8 top = img.at(col, first + 1), bot = img.at(col, last - 1);
  EXPECT_NEAR(top.r, kV1.r, 6);
  EXPECT_NEAR(top.g, kV1.g, 6);
  EXPECT_NEAR(top.b, kV1.b, 6);
  EXPECT_NEAR(bot.r, kV0.r, 6);
  EXPECT_NEAR(bot.g, kV0.g, 6);
  EXPECT_NEAR(bot.b, kV0.b, 6);
  // The middle of entry 128 of 256 (value 5 + 3 * 128.5 / 256) shows that entry exactly.
  expectColor(at(cb.x + cb.w / 2, pl.colorbar_map(5.0 + 3.0 * 128.5 / 256.0)), kV12,
              "colour bar middle");
  // Its ticks are inside [min, max] and include a labelled value near each end.
  const auto& t = pl.colorbar_axis.ticks.values;
  ASSERT_GE(t.size(), 2u);
  EXPECT_GE(t.front(), 5.0);
  EXPECT_LE(t.back(), 8.0);
  EXPECT_EQ(pl.colorbar_axis.labels.labels.size(), t.size());
}

TEST_F(HeatMapPanel, ExplicitColourRangeAndMissingValues) {
  Figure f = grid();
  f.panels[0].heatmap->vmin = 5.0;
  f.panels[0].heatmap->vmax = 11.0;  // 8 is now the middle
  f.panels[0].heatmap->values[0] = std::nan("");
  const FigureLayout l = layoutFigure(f, fonts);
  const Image im = renderImage(f, fonts, kScale);
  const auto& p = l.panels[0];
  const auto px = [&](double x, double y) {
    return im.at(static_cast<int>(kScale * p.x(x)), static_cast<int>(kScale * p.y(y)));
  };
  expectColor(px(3.5, 10.5), kV12, "8 of [5, 11]");
  expectColor(px(0.5, 10.5), Rgba8{0x9A, 0x9A, 0x9A, 255}, "NaN cell is grey");
}

TEST_F(HeatMapPanel, BadGridIsRejected) {
  Figure f = grid();
  f.panels[0].heatmap->values.pop_back();
  EXPECT_THROW(layoutFigure(f, fonts), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::graphics::plot
