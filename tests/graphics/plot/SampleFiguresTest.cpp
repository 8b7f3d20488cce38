// Every sample figure renders readably: nothing cut at the edges, legends off the data,
// labels inside the page, tick labels apart; and writes its three files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SampleFigures.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/plot/Style.h"
#include "graphics/plot/TextFormat.h"
#include "graphics/plot/Ticks.h"
#include "graphics/raster/Png.h"
#include "graphics/raster/Text.h"

namespace spacearm::graphics::plot {
namespace {

using graphics::raster::decodePng;
using graphics::raster::Image;
using graphics::raster::Rgba8;

class SampleFigure : public ::testing::TestWithParam<std::size_t> {
 protected:
  Fonts fonts;
};

TEST_P(SampleFigure, IsReadable) {
  const auto all = samples::all();
  const auto& [name, fig] = all.at(GetParam());
  SCOPED_TRACE(name);
  const FigureLayout l = layoutFigure(fig, fonts);
  const Image img = decodePng(renderPng(fig, fonts, 2.0));
  ASSERT_EQ(img.width(), static_cast<int>(std::ceil(l.width * 2)));
  ASSERT_EQ(img.height(), static_cast<int>(std::ceil(l.height * 2)));

  // Nothing drawn in the outer 3 px ring: no label runs off the page.
  for (int x = 0; x < img.width(); ++x)
    for (int y : {0, 1, 2, img.height() - 3, img.height() - 2, img.height() - 1})
      ASSERT_EQ(img.at(x, y), (Rgba8{255, 255, 255, 255})) << "at " << x << "," << y;
  for (int y = 0; y < img.height(); ++y)
    for (int x : {0, 1, 2, img.width() - 3, img.width() - 2, img.width() - 1})
      ASSERT_EQ(img.at(x, y), (Rgba8{255, 255, 255, 255})) << "at " << x << "," << y;

  const raster::Measurer m;
  const raster::TextStyle ts = fonts.at(style::tickLabel());
  const Rect page{0, 0, l.width, l.height};
  for (std::size_t i = 0; i < l.panels.size(); ++i) {
    const auto& pl = l.panels[i];
    const auto& p = fig.panels[i];
    EXPECT_GE(pl.plot.x, 0);
    EXPECT_LE(pl.plot.right(), l.width);
    EXPECT_GE(pl.y_axis.ticks.values.size(), 2u);
    // Tick labels across do not touch.
    if (pl.x_tick_labels && !pl.x_labels_rotated)
      for (std::size_t k = 1; k < pl.x_axis.ticks.values.size(); ++k) {
        const double gap = pl.x(pl.x_axis.ticks.values[k]) - pl.x(pl.x_axis.ticks.values[k - 1]);
        const double need = (m.text().width(pl.x_axis.labels.labels[k], ts) +
                             m.text().width(pl.x_axis.labels.labels[k - 1], ts)) /
                            2;
        EXPECT_GT(gap, need + 4) << "x tick labels " << k - 1 << " and " << k;
      }
    // The legend is on the page and, inside the plot, over none of the series.
    if (pl.legend.placement != LegendPlacement::Hidden) {
      const Rect b = pl.legend.box;
      EXPECT_GE(b.x, page.x);
      EXPECT_LE(b.right(), page.right());
      EXPECT_GE(b.y, page.y);
      EXPECT_LE(b.bottom(), page.bottom());
      if (pl.legend.placement != LegendPlacement::Outside) {
        for (const auto& s : p.lines)
          for (std::size_t k = 0; k < s.x.size(); ++k)
            EXPECT_FALSE(b.contains({pl.x(s.x[k]), pl.y(s.y[k])})) << "line point " << k;
        for (const auto& s : p.points)
          for (std::size_t k = 0; k < s.x.size(); ++k)
            EXPECT_FALSE(b.contains({pl.x(s.x[k]), pl.y(s.y[k])})) << "point " << k;
      } else {
        EXPECT_GE(b.x, pl.plot.right());
      }
    }
    // Marker labels: above the plot (never over data), within its width, apart from each
    // other and from the panel title.
    const Rect& title_box = pl.title_box;
    if (!p.title.empty()) {
      EXPECT_GE(title_box.x, style::kPad - 1e-9);
      EXPECT_LE(title_box.right(), l.width - style::kPad + 1e-9) << "the panel title is cut";
    }
    for (std::size_t a = 0; a < pl.marker_labels.size(); ++a) {
      const Rect& box = pl.marker_labels[a].box;
      if (box.w <= 0) continue;
      EXPECT_LE(box.bottom(), pl.plot.y);
      EXPECT_GE(box.y, pl.slot.y);
      EXPECT_GE(box.x, pl.plot.x - 0.01);
      EXPECT_LE(box.right(), pl.plot.right() + 0.01);
      if (!p.title.empty()) {
        EXPECT_FALSE(box.intersects(title_box)) << "marker label " << a;
      }
      for (std::size_t b = 0; b < a; ++b)
        EXPECT_FALSE(box.intersects(pl.marker_labels[b].box)) << a << " and " << b;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, SampleFigure, ::testing::Range<std::size_t>(0, 7));

// Long texts are not cut: a long title wraps (and gets smaller if three lines are not enough),
// crowded marker labels stack in rows.
TEST(SampleFigures, LongTextsStayOnThePage) {
  Fonts fonts;
  Figure f = samples::trajectory();
  f.width = 360;
  f.title = "A very long figure title that would never fit across a narrow figure of this width";
  f.panels[0].markers.push_back({5.5, "a second label close to the first"});
  f.panels[0].markers.push_back({6.0, "and a third one"});
  const FigureLayout l = layoutFigure(f, fonts);
  const raster::Measurer m;
  ASSERT_EQ(l.title_lines.size(), 2u);
  EXPECT_LE(l.title_style.size, style::title().size);
  std::string joined;
  for (const auto& line : l.title_lines) {
    EXPECT_LE(m.text().width(line, fonts.at(l.title_style)), f.width - 2 * style::kPad + 1e-9)
        << line;
    joined += (joined.empty() ? "" : " ") + line;
  }
  EXPECT_EQ(joined, f.title);
  // A title of four lines' worth is set smaller to keep to three, never below the minimum.
  Figure g = f;
  g.title = f.title + " and then some more words to make it longer still, and more";
  const FigureLayout lg = layoutFigure(g, fonts);
  EXPECT_EQ(lg.title_lines.size(), 3u);
  EXPECT_LT(lg.title_style.size, style::title().size);
  EXPECT_GE(lg.title_style.size, style::kMinTitleSize);
  const auto& ml = l.panels[0].marker_labels;
  ASSERT_EQ(ml.size(), 5u);
  EXPECT_GT(std::max({ml[3].row, ml[4].row}), 0) << "crowded labels go up a row";
  for (std::size_t a = 0; a < ml.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (ml[a].box.w > 0 && ml[b].box.w > 0) {
        EXPECT_FALSE(ml[a].box.intersects(ml[b].box)) << a << " and " << b;
      }
  const Image img = decodePng(renderPng(f, fonts));
  for (int x = 0; x < img.width(); ++x) {
    EXPECT_EQ(img.at(x, 0), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(img.at(x, img.height() - 1), (Rgba8{255, 255, 255, 255}));
  }
  for (int y = 0; y < img.height(); ++y) {
    EXPECT_EQ(img.at(0, y), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(img.at(img.width() - 1, y), (Rgba8{255, 255, 255, 255}));
  }
}

// The y axis's "×10ⁿ" stands left of the plot on the panel title's line: a title too wide to
// start at the plot's edge wraps there rather than running over it (the default report's
// end-effector error, 3e-11 m, under its long panel title).
TEST(SampleFigures, APanelTitleKeepsClearOfTheScaleFactor) {
  Fonts fonts;
  Figure f;
  f.width = 440;
  Panel p;
  p.title = "distance of the end effector from the task's desired point";
  p.y.label = axisLabel("position error", "|x_d - x|", "m");
  std::vector<double> t(71), e(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 0.05 * static_cast<double>(i);
    e[i] = 3e-11 * std::sin(t[i]) * std::sin(t[i]);
  }
  p.lines.push_back({"", t, e, std::nullopt, Dash::Solid, 1.6});
  p.height = 200;
  f.panels.push_back(p);
  // A second panel whose labels (0.00 ... 0.06) set the figure's left margin, as in the report.
  Panel rate;
  rate.title = "the base's angular rate";
  rate.y.label = axisLabel("base rate", "|w_b|", "rad/s");
  std::vector<double> omega(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) omega[i] = 0.0585 * std::sin(t[i] / 3.5 * 3.14159);
  rate.lines.push_back({"", t, omega, std::nullopt, Dash::Solid, 1.6});
  rate.height = 200;
  f.panels.push_back(rate);
  const FigureLayout l = layoutFigure(f, fonts);
  const PanelLayout& pl = l.panels[0];
  ASSERT_EQ(pl.y_axis.labels.scale_exp, -11);
  const raster::Measurer m;
  const raster::TextStyle ts = fonts.at(style::tickLabel());
  const std::string suffix = scaleSuffix(pl.y_axis.labels.scale_exp);
  const double w = m.text().width(suffix, ts), h = m.text().height(ts);
  const Rect scale{pl.plot.x - 2.0 - w, pl.plot.y - 3.0 - h, w, h};
  EXPECT_FALSE(scale.intersects(pl.title_box));
  EXPECT_GE(pl.title_box.x, pl.plot.x);
  EXPECT_LE(pl.title_box.right(), l.width - style::kPad + 1e-9);
  EXPECT_EQ(pl.title_lines.size(), 2u);
}

TEST(SampleFigures, ThereAreSevenKinds) {
  EXPECT_EQ(samples::all().size(), 7u);
}

}  // namespace
}  // namespace spacearm::graphics::plot
