// Log and symlog axes: hand-computed ticks and labels, the data-to-page map, degenerate ranges
// and non-positive values through the layout, and a drawn line that breaks where it should.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/plot/ScaleTicks.h"

namespace spacearm::graphics::plot {
namespace {

using V = std::vector<double>;
using S = std::vector<std::string>;

// ---- Ticks and labels.

// [1e-3, 1e2]: six decades inside, all labelled; minor ticks 2..9 x 10^k for k = -3 .. 1
// (8 x 5 = 40; 2e2 is beyond 1e2 and 9e-4 below 1e-3).
TEST(LogTicks, SixDecadesAllLabelled) {
  const ScaleTicks t = logTicks(1e-3, 1e2);
  EXPECT_EQ(t.major.values, (V{1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0}));
  EXPECT_EQ(t.labels.labels, (S{"10\u207B\u00B3", "10\u207B\u00B2", "10\u207B\u00B9", "10\u2070",
                                "10\u00B9", "10\u00B2"}));
  EXPECT_EQ(t.labels.scale_exp, 0);
  ASSERT_EQ(t.minor.size(), 40u);
  EXPECT_EQ(t.minor.front(), 2e-3);
  EXPECT_EQ(t.minor[7], 9e-3);
  EXPECT_EQ(t.minor[8], 2e-2);
  EXPECT_EQ(t.minor.back(), 90.0);
}

// Stride 2 counts down from the top decade (10²): 10², 10⁰, 10⁻² labelled; 10¹, 10⁻¹, 10⁻³
// become the minor ticks, and there are no 2..9 x 10^k.
TEST(LogTicks, StrideKeepsTheTopDecade) {
  const ScaleTicks t = logTicks(1e-3, 1e2, 2);
  EXPECT_EQ(t.major.values, (V{1e-2, 1.0, 100.0}));
  EXPECT_EQ(t.labels.labels, (S{"10\u207B\u00B2", "10\u2070", "10\u00B2"}));
  EXPECT_EQ(t.minor, (V{1e-3, 1e-1, 10.0}));
}

// [2, 40]: one decade (10) inside, so 1-2-5 ticks: 2, 5, 10, 20; the other multiples minor.
TEST(LogTicks, UnderTwoDecadesGivesOneTwoFive) {
  const ScaleTicks t = logTicks(2.0, 40.0);
  EXPECT_EQ(t.major.values, (V{2, 5, 10, 20}));
  EXPECT_EQ(t.labels.labels, (S{"2", "5", "10\u00B9", "2\u00D710\u00B9"}));
  EXPECT_EQ(t.minor, (V{3, 4, 6, 7, 8, 9, 30, 40}));
}

// [0.15, 0.8]: no decade; 0.2 and 0.5 labelled, 0.3 0.4 0.6 0.7 0.8 minor (nearest doubles).
TEST(LogTicks, WithinADecade) {
  const ScaleTicks t = logTicks(0.15, 0.8);
  EXPECT_EQ(t.major.values, (V{0.2, 0.5}));
  EXPECT_EQ(t.labels.labels, (S{"2\u00D710\u207B\u00B9", "5\u00D710\u207B\u00B9"}));
  EXPECT_EQ(t.minor, (V{0.3, 0.4, 0.6, 0.7, 0.8}));
}

// [0.25, 0.45]: neither 1-2-5 has two ticks (none inside) nor every multiple (0.3, 0.4 only
// ... which is two): 3×10⁻¹ and 4×10⁻¹.
TEST(LogTicks, EveryMultipleWhenOneTwoFiveHasTooFew) {
  const ScaleTicks t = logTicks(0.25, 0.45);
  EXPECT_EQ(t.major.values, (V{0.3, 0.4}));
  EXPECT_EQ(t.labels.labels, (S{"3\u00D710\u207B\u00B9", "4\u00D710\u207B\u00B9"}));
  EXPECT_TRUE(t.minor.empty());
}

// [3.1, 3.9]: no multiple of a decade inside: plain linear ticks, at least two, inside, evenly
// spaced and written as decimals.
TEST(LogTicks, NarrowRangeFallsBackToLinearTicks) {
  const ScaleTicks t = logTicks(3.1, 3.9);
  ASSERT_GE(t.major.values.size(), 2u);
  const double step = t.major.values[1] - t.major.values[0];
  for (std::size_t i = 0; i < t.major.values.size(); ++i) {
    EXPECT_GE(t.major.values[i], 3.1);
    EXPECT_LE(t.major.values[i], 3.9);
    if (i > 0) {
      EXPECT_NEAR(t.major.values[i] - t.major.values[i - 1], step, 1e-12);
    }
    EXPECT_EQ(t.labels.labels[i].substr(0, 2), "3.") << t.labels.labels[i];
  }
  EXPECT_TRUE(t.minor.empty());
}

TEST(LogTicks, RejectsNonPositiveRanges) {
  EXPECT_THROW(logTicks(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(logTicks(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(logTicks(2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(logTicks(1.0, 10.0, 0), std::invalid_argument);
}

// [-100, 1000], c = 1: −10², −10¹, −10⁰, 0, 10⁰ ... 10³; minor ±2..9 x 10^k beyond 1:
// negatives 2..9 and 20..90 (16), positives up to 900 (24).
TEST(SymlogTicks, DecadesBothSidesAndZero) {
  const ScaleTicks t = symlogTicks(-100.0, 1000.0, 1.0);
  EXPECT_EQ(t.major.values, (V{-100, -10, -1, 0, 1, 10, 100, 1000}));
  const std::string m = "\u2212";
  EXPECT_EQ(t.labels.labels, (S{m + "10\u00B2", m + "10\u00B9", m + "10\u2070", "0", "10\u2070",
                                "10\u00B9", "10\u00B2", "10\u00B3"}));
  ASSERT_EQ(t.minor.size(), 40u);
  EXPECT_EQ(t.minor.front(), -90.0);
  EXPECT_EQ(t.minor[15], -2.0);
  EXPECT_EQ(t.minor[16], 2.0);
  EXPECT_EQ(t.minor.back(), 900.0);
}

// Stride 2 from the top decade (10³): k = 3 and 1 on both sides, and 0.
TEST(SymlogTicks, StrideCountsFromTheLargestDecadeOfEitherSide) {
  const ScaleTicks t = symlogTicks(-100.0, 1000.0, 1.0, 2);
  EXPECT_EQ(t.major.values, (V{-10, 0, 10, 1000}));
  EXPECT_EQ(t.minor, (V{-100, -1, 1, 100}));
}

// A linear width that is not a decade: the decades from the first one above it.
TEST(SymlogTicks, DecadesStartAboveTheLinearWidth) {
  const ScaleTicks t = symlogTicks(-50.0, 50.0, 3.0);
  EXPECT_EQ(t.major.values, (V{-10, 0, 10}));
  EXPECT_EQ(t.minor, (V{-50, -40, -30, -20, 20, 30, 40, 50}));
}

// All of the range inside the linear part: only 0 would be labelled, so linear ticks (by hand
// as in TicksTest: m = 3 over [-0.5, 0.5] gives halves).
TEST(SymlogTicks, InsideTheLinearPartFallsBackToLinearTicks) {
  const ScaleTicks t = symlogTicks(-0.5, 0.5, 1.0);
  EXPECT_EQ(t.major.values, (V{-0.5, 0.0, 0.5}));
  EXPECT_EQ(t.labels.labels, (S{"\u22120.5", "0.0", "0.5"}));
}

TEST(SymlogTicks, RejectsBadInput) {
  EXPECT_THROW(symlogTicks(1.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(symlogTicks(-1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(symlogTicks(-1.0, 1.0, 1.0, 0), std::invalid_argument);
}

// ---- The data-to-page map.

// Log over [1e-2, 1e2] on 400 pt: four decades, 100 pt each.
TEST(AxisMapTest, LogPlacesDecadesEvenly) {
  const AxisMap m{1e-2, 1e2, 0.0, 400.0, {Scale::Log}};
  EXPECT_DOUBLE_EQ(m(1e-2), 0.0);
  EXPECT_DOUBLE_EQ(m(1.0), 200.0);
  EXPECT_DOUBLE_EQ(m(10.0), 300.0);
  EXPECT_NEAR(m(2.0), 200.0 + 100.0 * std::log10(2.0), 1e-9);
  EXPECT_TRUE(std::isnan(m(0.0)));
  EXPECT_TRUE(std::isnan(m(-1.0)));
  EXPECT_NEAR(m.inverse(300.0), 10.0, 1e-12);
}

// Symlog c = 1 over [-100, 100] on 600 pt (a y axis: 600 at the bottom): forward(±100) = ±3,
// so a unit of forward is 100 pt; 0.5 is in the linear part (forward 0.5), 10 at forward 2.
TEST(AxisMapTest, SymlogIsLinearInsideAndLogarithmicOutside) {
  const AxisMap m{-100.0, 100.0, 600.0, 0.0, {Scale::SymLog, 1.0}};
  EXPECT_DOUBLE_EQ(m(0.0), 300.0);
  EXPECT_DOUBLE_EQ(m(0.5), 250.0);
  EXPECT_DOUBLE_EQ(m(1.0), 200.0);
  EXPECT_DOUBLE_EQ(m(10.0), 100.0);
  EXPECT_DOUBLE_EQ(m(-10.0), 500.0);
  EXPECT_DOUBLE_EQ(m(100.0), 0.0);
  EXPECT_NEAR(m.inverse(150.0), std::sqrt(10.0), 1e-12);  // forward 1.5
  EXPECT_NEAR(m.inverse(275.0), 0.25, 1e-12);
}

// ---- Through the layout.

const Fonts& fonts() {
  static const Fonts f;
  return f;
}

Figure onePanel(const V& x, const V& y, Scale scale) {
  Figure f;
  f.width = 440;
  Panel p;
  p.height = 240;
  p.lines.push_back({"", x, y});
  p.y.scale = scale;
  f.panels.push_back(p);
  return f;
}

// All values 5: a decade either side of log10 5 and the 4 % margin of those two decades:
// [10^(log10 5 - 1.08), 10^(log10 5 + 1.08)]; 10⁰ and 10¹ labelled.
TEST(ScaleLayout, LogOfOneValueSpansADecadeEitherSide) {
  const FigureLayout l = layoutFigure(onePanel({0, 1, 2}, {5, 5, 5}, Scale::Log), fonts());
  const AxisLayout& y = l.panels[0].y_axis;
  EXPECT_NEAR(std::log10(y.min), std::log10(5.0) - 1.08, 1e-12);
  EXPECT_NEAR(std::log10(y.max), std::log10(5.0) + 1.08, 1e-12);
  EXPECT_EQ(y.ticks.values, (V{1.0, 10.0}));
  EXPECT_EQ(y.labels.labels, (S{"10\u2070", "10\u00B9"}));
}

// Values <= 0 are left out of a log axis's range: [1e-3, 1e2] with 4 % of its five decades;
// no tick (major or minor) outside the range.
TEST(ScaleLayout, LogIgnoresNonPositiveValues) {
  const FigureLayout l =
      layoutFigure(onePanel({0, 1, 2, 3, 4}, {-1, 0, 1e-3, 1e2, 0}, Scale::Log), fonts());
  const AxisLayout& y = l.panels[0].y_axis;
  EXPECT_NEAR(std::log10(y.min), -3.2, 1e-12);
  EXPECT_NEAR(std::log10(y.max), 2.2, 1e-12);
  EXPECT_EQ(y.ticks.values.front(), 1e-3);
  EXPECT_EQ(y.ticks.values.back(), 1e2);
  EXPECT_TRUE(std::isnan(l.panels[0].y(0.0)));
  for (double v : y.minor) {
    EXPECT_GE(v, y.min);
    EXPECT_LE(v, y.max);
  }
}

// A range far below 1: ticks beyond it (here 1e-29, 1e-30) are not taken as inside.
TEST(LogTicks, TinyRangesKeepTheirEnds) {
  const ScaleTicks t = logTicks(3e-29, 2e3, 3);
  EXPECT_EQ(t.major.values.front(), 1e-27);
  EXPECT_EQ(t.minor.front(), 1e-28);
  EXPECT_EQ(t.major.values.back(), 1e3);
}

// Nothing positive: the decade [1, 10] and its margin.
TEST(ScaleLayout, LogWithNothingPositiveShowsOneDecade) {
  const FigureLayout l = layoutFigure(onePanel({0, 1}, {0, -2}, Scale::Log), fonts());
  const AxisLayout& y = l.panels[0].y_axis;
  EXPECT_NEAR(std::log10(y.min), -0.04, 1e-12);
  EXPECT_NEAR(std::log10(y.max), 1.04, 1e-12);
  EXPECT_EQ(y.ticks.values, (V{1.0, 10.0}));
}

// Every value 0 on a symlog axis: c = 1, forward range ±1 and its margin, ±10⁰ and 0.
TEST(ScaleLayout, SymlogOfZerosIsTheUnitLinearPart) {
  const FigureLayout l = layoutFigure(onePanel({0, 1}, {0, 0}, Scale::SymLog), fonts());
  const AxisLayout& y = l.panels[0].y_axis;
  EXPECT_EQ(y.scale.linear_width, 1.0);
  EXPECT_NEAR(y.max, std::pow(10.0, 0.08), 1e-12);
  EXPECT_NEAR(y.min, -std::pow(10.0, 0.08), 1e-12);
  EXPECT_EQ(y.ticks.values, (V{-1, 0, 1}));
}

// The automatic linear width: eight decades below the largest |v| (1e3 -> 1e-5), unless the
// smallest non-zero |v| is a larger decade (20 -> 10).
TEST(ScaleLayout, SymlogLinearWidthFromTheData) {
  EXPECT_DOUBLE_EQ(layoutFigure(onePanel({0, 1, 2}, {-1e3, 1e-9, 5e-2}, Scale::SymLog), fonts())
                       .panels[0]
                       .y_axis.scale.linear_width,
                   1e-5);
  EXPECT_EQ(symlogLinearWidth({-2.5e3, 1e-12, 0.0, NAN}), 1e-5);  // floor(log10 2500) = 3
  EXPECT_DOUBLE_EQ(layoutFigure(onePanel({0, 1}, {-1e3, 20}, Scale::SymLog), fonts())
                       .panels[0]
                       .y_axis.scale.linear_width,
                   10.0);
  Figure given = onePanel({0, 1}, {-1e3, 20}, Scale::SymLog);
  given.panels[0].y.linear_width = 0.5;
  EXPECT_EQ(layoutFigure(given, fonts()).panels[0].y_axis.scale.linear_width, 0.5);
}

TEST(ScaleLayout, RejectsWhatALogAxisCannotShow) {
  Figure f = onePanel({0, 1}, {1, 2}, Scale::Log);
  f.panels[0].y.min = 0.0;
  EXPECT_THROW(layoutFigure(f, fonts()), std::invalid_argument);
  Figure w = onePanel({0, 1}, {1, 2}, Scale::SymLog);
  w.panels[0].y.linear_width = -1.0;
  EXPECT_THROW(layoutFigure(w, fonts()), std::invalid_argument);
  // A bar chart's categories stand on a linear x; its values may take a log y.
  Figure bars;
  Panel p;
  p.bars = BarChart{{"a"}, {{"s", {1.0}}}};
  p.x.scale = Scale::Log;
  bars.panels.push_back(p);
  EXPECT_THROW(layoutFigure(bars, fonts()), std::invalid_argument);
  bars.panels[0].x.scale = Scale::Linear;
  bars.panels[0].y.scale = Scale::Log;
  EXPECT_NO_THROW(layoutFigure(bars, fonts()));
}

// ---- Drawn: the line is where the map says, and it breaks at a value <= 0.

bool dark(graphics::raster::Rgba8 c) {
  return c.r < 100 && c.g < 100 && c.b < 100;
}

TEST(ScaleDrawing, LogLineLandsOnItsDecadeAndBreaksAtZero) {
  // y = 10 from x = 0 to 1, then 0 at x = 2 (not drawn), then 10 again from x = 3 to 4.
  Figure f = onePanel({0, 1, 2, 3, 4}, {10, 10, 0, 10, 10}, Scale::Log);
  f.panels[0].y.min = 1.0;
  f.panels[0].y.max = 100.0;
  f.panels[0].x.grid = f.panels[0].y.grid = false;
  f.panels[0].lines[0].color = okabe_ito::black;
  f.panels[0].lines[0].width = 1.0;
  const FigureLayout l = layoutFigure(f, fonts());
  const PanelLayout& pl = l.panels[0];
  EXPECT_NEAR(pl.y(10.0), pl.plot.y + pl.plot.h / 2, 1e-9);  // 10 is half way up [1, 100]
  const graphics::raster::Image img = renderImage(f, fonts(), 2.0);
  const auto px = [&](double x, double y) {
    return img.at(static_cast<int>(std::lround(2 * x)), static_cast<int>(std::lround(2 * y)));
  };
  const double y10 = pl.y(10.0);
  EXPECT_TRUE(dark(px(pl.x(0.5), y10))) << "the line at y = 10 is missing";
  EXPECT_TRUE(dark(px(pl.x(3.5), y10))) << "the line at y = 10 is missing after the break";
  for (double x = 1.2; x <= 2.8; x += 0.1)
    for (double dy = -2.0; dy <= 2.0; dy += 0.5)
      EXPECT_FALSE(dark(px(pl.x(x), y10 + dy))) << "a line through the value 0 at x = " << x;
}

}  // namespace
}  // namespace spacearm::graphics::plot
