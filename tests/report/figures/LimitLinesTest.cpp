// The joints' limits on the torque and angle figures: the commanded torque beside the applied
// one, the effort limit +-effort and the angle limits as lines, in the model and in the pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "graphics/plot/Color.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/raster/Png.h"
#include "report/figures/RunFigures.h"
#include "sim/ClosedLoopTrace.h"

namespace spacearm::report {
namespace {

// One joint clipped to 0.5 N m: u_c = 2 cos t, u = clamp(u_c), q = 0.6 sin t, over 0..6 s.
sim::Trace clippedTrace() {
  sim::Trace trace(sim::closedLoopTraceColumns(1, /*saturated=*/true));
  const auto& c = trace.columns();
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.01 * i, uc = 2 * std::cos(t);
    std::vector<double> row(c.size(), 0.0);
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (c[j] == "t") row[j] = t;
      if (c[j] == "uc2") row[j] = uc;
      if (c[j] == "u2" || c[j] == "tau2") row[j] = std::max(-0.5, std::min(0.5, uc));
      if (c[j] == "q2") row[j] = 0.6 * std::sin(t);
    }
    trace.appendRow(row);
  }
  return trace;
}

RunInfo limitedInfo() {
  RunInfo info;
  info.controller = "ctc";
  model::JointLimits l;
  l.effort = 0.5;
  l.lower = -0.4;
  l.upper = 0.5;
  info.limits = {l};
  return info;
}

const graphics::plot::LineSeries* lineNamed(const graphics::plot::Panel& p,
                                            const std::string& name) {
  for (const auto& l : p.lines)
    if (l.name == name) return &l;
  return nullptr;
}

// How many lines of the panel are flat at y.
int flatLinesAt(const graphics::plot::Panel& p, double y) {
  int n = 0;
  for (const auto& l : p.lines)
    if (l.y.size() == 2 && l.y[0] == y && l.y[1] == y) ++n;
  return n;
}

TEST(LimitLines, TheTorqueFigureDrawsTheCommandedTorqueAndTheEffortLimit) {
  const sim::Trace trace = clippedTrace();
  const graphics::plot::Figure f = runFigure(RunFigure::Torque, trace, limitedInfo());
  ASSERT_EQ(f.panels.size(), 1u);
  const graphics::plot::Panel& p = f.panels[0];
  const auto* uc = lineNamed(p, "commanded torque u_c\u2082");
  ASSERT_NE(uc, nullptr);
  EXPECT_EQ(uc->y, trace.column("uc2"));
  ASSERT_NE(lineNamed(p, "controller torque u\u2082"), nullptr);
  const auto* limit = lineNamed(p, "effort limit \u00B10.5 N m");
  ASSERT_NE(limit, nullptr);
  EXPECT_EQ(limit->x, (std::vector<double>{0.0, 6.0}));
  EXPECT_EQ(flatLinesAt(p, 0.5), 1);
  EXPECT_EQ(flatLinesAt(p, -0.5), 1);
  // No limit: no line, and no commanded torque without its column.
  RunInfo plain = limitedInfo();
  plain.limits.clear();
  const graphics::plot::Figure g = runFigure(RunFigure::Torque, trace, plain);
  EXPECT_EQ(flatLinesAt(g.panels[0], 0.5), 0);
}

TEST(LimitLines, TheAngleFigureDrawsTheAngleLimits) {
  const graphics::plot::Figure f = runFigure(RunFigure::Trajectory, clippedTrace(), limitedInfo());
  const graphics::plot::Panel& p = f.panels[0];
  ASSERT_NE(lineNamed(p, "angle limits \u22120.4 to 0.5 rad"), nullptr);
  EXPECT_EQ(flatLinesAt(p, -0.4), 1);
  EXPECT_EQ(flatLinesAt(p, 0.5), 1);
}

// In the PNG: the row of +effort is dotted vermillion across the plot, the row midway between
// the limit and zero is not.
TEST(LimitLines, TheEffortLimitIsInThePixels) {
  graphics::plot::Fonts fonts;
  const graphics::plot::Figure f = runFigure(RunFigure::Torque, clippedTrace(), limitedInfo());
  const graphics::plot::FigureLayout layout = graphics::plot::layoutFigure(f, fonts);
  const graphics::raster::Image img =
      graphics::raster::decodePng(graphics::plot::renderPng(f, fonts, 2.0));
  const auto& pl = layout.panels[0];
  const graphics::plot::Color v = graphics::plot::okabe_ito::vermillion;
  auto share = [&](double value) {
    const int y = static_cast<int>(std::lround(2 * pl.y(value)));
    int hits = 0, all = 0;
    for (int x = static_cast<int>(2 * pl.plot.x) + 4; x < static_cast<int>(2 * pl.plot.right()) - 4;
         ++x, ++all) {
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy) {
        const graphics::raster::Rgba8 c = img.at(x, y + dy);
        near = near || (std::abs(c.r - std::lround(255 * v.r)) < 40 &&
                        std::abs(c.g - std::lround(255 * v.g)) < 40 &&
                        std::abs(c.b - std::lround(255 * v.b)) < 40);
      }
      hits += near;
    }
    return static_cast<double>(hits) / all;
  };
  EXPECT_GT(share(0.5), 0.3);
  EXPECT_GT(share(-0.5), 0.3);
  EXPECT_LT(share(0.25), 0.02);
}

}  // namespace
}  // namespace spacearm::report
