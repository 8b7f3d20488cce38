// The legend goes to the corner with no data under it, else outside the plot.
#include <gtest/gtest.h>

#include <cmath>

#include "graphics/plot/Layout.h"
#include "graphics/plot/Legend.h"

namespace spacearm::graphics::plot {
namespace {

const Rect kPlot{100, 50, 400, 300};

TEST(LegendPlace, TakesTheFirstEmptyCorner) {
  // Data only in the upper right quarter: upper left is the first empty corner.
  std::vector<Point> s;
  for (int i = 0; i < 50; ++i) s.push_back({400.0 + 2 * i, 60.0 + i});
  const auto c = chooseLegendPlace(kPlot, 80, 40, s, LegendPlacement::Auto, 6, 520);
  EXPECT_EQ(c.placement, LegendPlacement::UpperLeft);
  EXPECT_DOUBLE_EQ(c.box.x, 106);
  EXPECT_DOUBLE_EQ(c.box.y, 56);
  EXPECT_EQ(c.covered, 0u);
}

TEST(LegendPlace, UpperRightWhenNothingIsThere) {
  const auto c = chooseLegendPlace(kPlot, 80, 40, {}, LegendPlacement::Auto, 6, 520);
  EXPECT_EQ(c.placement, LegendPlacement::UpperRight);
  EXPECT_DOUBLE_EQ(c.box.right(), kPlot.right() - 6);
}

TEST(LegendPlace, OutsideWhenEveryCornerHoldsData) {
  const std::vector<Point> s = {{120, 70}, {480, 70}, {120, 330}, {480, 330}};
  const auto c = chooseLegendPlace(kPlot, 80, 40, s, LegendPlacement::Auto, 6, 520);
  EXPECT_EQ(c.placement, LegendPlacement::Outside);
  EXPECT_DOUBLE_EQ(c.box.x, 520);
  EXPECT_FALSE(c.box.intersects(kPlot));
}

TEST(LegendPlace, AFixedCornerIsKeptAndItsCoverCounted) {
  const std::vector<Point> s = {{480, 70}, {470, 75}};
  const auto c = chooseLegendPlace(kPlot, 80, 40, s, LegendPlacement::UpperRight, 6, 520);
  EXPECT_EQ(c.placement, LegendPlacement::UpperRight);
  EXPECT_EQ(c.covered, 2u);
}

TEST(LegendPlace, PolylineSamplesFollowTheSegments) {
  std::vector<Point> out;
  const std::vector<Point> pts = {{0, 0}, {10, 0}, {NAN, NAN}, {20, 0}, {20, 4}};
  samplePolyline(pts, 2.0, Rect{-1, -1, 100, 100}, out);
  // 0,2,4,6,8 on the first segment, 10 (its end), then 20,0 20,2, then 20,4.
  ASSERT_EQ(out.size(), 9u);
  EXPECT_DOUBLE_EQ(out[4].x, 8.0);
  EXPECT_DOUBLE_EQ(out.back().y, 4.0);
}

// Through the layout: the legend box of a figure never covers the line, checked densely in
// data space with the panel's public map.
TEST(LegendLayout, FigureLegendAvoidsTheData) {
  Fonts fonts;
  Figure f;
  Panel p;
  std::vector<double> x, y1, y2;
  for (int i = 0; i <= 200; ++i) {
    x.push_back(i / 200.0);
    y1.push_back(std::pow(i / 200.0, 4));  // low on the left, up in the upper right
    y2.push_back(0.9 * std::pow(i / 200.0, 3));
  }
  p.lines.push_back({"first series", x, y1});
  p.lines.push_back({"second series", x, y2});
  f.panels.push_back(p);
  const auto l = layoutFigure(f, fonts);
  const auto& pl = l.panels[0];
  EXPECT_EQ(pl.legend.placement, LegendPlacement::UpperLeft);
  ASSERT_EQ(pl.legend_entries.size(), 2u);
  for (int i = 0; i <= 10000; ++i) {
    const double t = i / 10000.0;
    EXPECT_FALSE(pl.legend.box.contains({pl.x(t), pl.y(std::pow(t, 4))})) << t;
    EXPECT_FALSE(pl.legend.box.contains({pl.x(t), pl.y(0.9 * std::pow(t, 3))})) << t;
  }
}

TEST(LegendLayout, CrowdedPlotPutsTheLegendOutsideAndKeepsItOnThePage) {
  Fonts fonts;
  Figure f;
  Panel p;
  std::vector<double> x, y;
  for (int i = 0; i <= 2000; ++i) {
    x.push_back(i / 2000.0);
    y.push_back(0.5 + 0.5 * std::sin(i * 0.37));  // fills the whole plot area
  }
  p.lines.push_back({"noise", x, y});
  f.panels.push_back(p);
  const auto l = layoutFigure(f, fonts);
  const auto& pl = l.panels[0];
  EXPECT_EQ(pl.legend.placement, LegendPlacement::Outside);
  EXPECT_GE(pl.legend.box.x, pl.plot.right());
  EXPECT_LE(pl.legend.box.right(), l.width);
}

TEST(LegendLayout, NoNamesNoLegend) {
  Fonts fonts;
  Figure f;
  Panel p;
  p.lines.push_back({"", {0, 1}, {0, 1}});
  f.panels.push_back(p);
  const auto l = layoutFigure(f, fonts);
  EXPECT_EQ(l.panels[0].legend.placement, LegendPlacement::Hidden);
}

}  // namespace
}  // namespace spacearm::graphics::plot
