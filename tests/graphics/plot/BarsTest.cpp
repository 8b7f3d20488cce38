// Bar geometry: rectangles computed by hand, and the drawn bars where barRect puts them.
#include <gtest/gtest.h>

#include "graphics/plot/Bars.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/raster/Png.h"

namespace spacearm::graphics::plot {
namespace {

void expectRect(const Rect& r, double x, double y, double w, double h) {
  EXPECT_NEAR(r.x, x, 1e-9);
  EXPECT_NEAR(r.y, y, 1e-9);
  EXPECT_NEAR(r.w, w, 1e-9);
  EXPECT_NEAR(r.h, h, 1e-9);
}

// Three categories over x in [-0.5, 2.5] on 100 pt to 400 pt (100 pt a category); y = 0 at
// 300 pt, y = 10 at 100 pt (20 pt a unit, up).
const AxisMap kX{-0.5, 2.5, 100.0, 400.0};
const AxisMap kY{0.0, 10.0, 300.0, 100.0};

TEST(BarRect, TwoSeriesSplitTheGroupAndAreInsetByAtMostSixTenthsOfAPoint) {
  // Group 0.8 wide about the category, 0.4 a series: category 1, series 0 spans
  // [0.6, 1.0] -> [210, 250] pt, inset 0.6 pt each side; value 5 -> 200 pt.
  expectRect(barRect(kX, kY, 1, 0, 2, 5.0), 210.6, 200.0, 38.8, 100.0);
  // Series 1 of category 2: [2.0, 2.4] -> [350, 390] pt; a negative value hangs from zero.
  expectRect(barRect(kX, kY, 2, 1, 2, -2.0), 350.6, 300.0, 38.8, 40.0);
  // Category 0, series 0: [-0.4, 0.0] -> [110, 150] pt.
  expectRect(barRect(kX, kY, 0, 0, 2, 10.0), 110.6, 100.0, 38.8, 200.0);
}

TEST(BarRect, NarrowBarsAreInsetByATenthOfTheirSlot) {
  // 10 pt a category, four series: 2 pt slots, inset 0.2 pt. Category 0, series 3 spans
  // [0.2, 0.4] -> [7, 9] pt.
  const AxisMap x{-0.5, 2.5, 0.0, 30.0};
  expectRect(barRect(x, kY, 0, 3, 4, 1.0), 7.2, 280.0, 1.6, 20.0);
}

TEST(BarRect, OnALogAxisABarStandsOnTheAxisLowerEnd) {
  // y from 1e-3 (300 pt) to 10 (100 pt): 50 pt a decade. A value of 1e-1 stands 100 pt tall
  // from the bottom (two decades); a value of 0 or below has no bar.
  AxisMap y{1e-3, 10.0, 300.0, 100.0};
  y.scale.kind = Scale::Log;
  expectRect(barRect(kX, y, 1, 0, 2, 1e-1), 210.6, 200.0, 38.8, 100.0);
  BarChart b;
  b.categories = {"a", "b"};
  b.series.push_back({"one", {0.0, 1.0}});
  int drawn = 0;
  forEachBar(b, kX, y, [&](const Rect& r, std::size_t) {
    ++drawn;
    EXPECT_NEAR(r.h, 150.0, 1e-9);  // 1 is three decades above 1e-3
  });
  EXPECT_EQ(drawn, 1);
}

TEST(BarRect, NoSeriesCountsAsOne) {
  // The whole group [0.6, 1.4] -> [210, 290] pt.
  expectRect(barRect(kX, kY, 1, 0, 0, 5.0), 210.6, 200.0, 78.8, 100.0);
}

TEST(BarRect, TheDrawnBarsStandWhereItSays) {
  Figure f;
  Panel p;
  BarChart b;
  b.categories = {"a", "b"};
  b.series.push_back({"one", {1.0, 2.0}, okabe_ito::blue});
  b.series.push_back({"two", {3.0, 0.5}, okabe_ito::vermillion});
  p.bars = b;
  p.y.grid = false;
  p.legend = LegendPlacement::Hidden;
  f.panels.push_back(p);
  const Fonts fonts;
  const FigureLayout l = layoutFigure(f, fonts);
  const PanelLayout& pl = l.panels.at(0);
  const graphics::raster::Image img = graphics::raster::decodePng(renderPng(f, fonts, 2.0));
  const auto at = [&](double x, double y) { return img.at(int(2 * x), int(2 * y)); };
  const Color colors[] = {okabe_ito::blue, okabe_ito::vermillion};
  for (std::size_t c = 0; c < 2; ++c)
    for (std::size_t s = 0; s < 2; ++s) {
      SCOPED_TRACE("category " + std::to_string(c) + " series " + std::to_string(s));
      const Rect r = barRect(pl.x, pl.y, c, s, 2, b.series[s].values[c]);
      const graphics::raster::Rgba8 inside = at(r.x + r.w / 2, r.y + r.h / 2);
      EXPECT_NEAR(inside.r, 255 * colors[s].r, 1.5);
      EXPECT_NEAR(inside.g, 255 * colors[s].g, 1.5);
      EXPECT_NEAR(inside.b, 255 * colors[s].b, 1.5);
      // White 2 pt above the bar's top and beside its outer edges.
      EXPECT_EQ(at(r.x + r.w / 2, r.y - 2.0), (graphics::raster::Rgba8{255, 255, 255, 255}));
      const double beside = s == 0 ? r.x - 2.0 : r.right() + 2.0;
      EXPECT_EQ(at(beside, r.y + r.h / 2), (graphics::raster::Rgba8{255, 255, 255, 255}));
    }
}

}  // namespace
}  // namespace spacearm::graphics::plot
