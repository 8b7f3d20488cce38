// RunFigures: spans, bands, panels, series, missing columns, readable pages, identical files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "base/AtomicFile.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "graphics/plot/Style.h"
#include "graphics/plot/TextFormat.h"
#include "graphics/raster/Png.h"
#include "graphics/raster/Text.h"
#include "graphics/raster/Utf8.h"
#include "report/figures/Attitude.h"
#include "report/figures/RunFigures.h"
#include "sim/ClosedLoopTrace.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

// A trace from named column functions of the sample index (unnamed columns are 0).
sim::Trace makeTrace(const std::vector<std::string>& columns, std::size_t rows,
                     const std::function<void(std::size_t, std::vector<double>&,
                                              const std::function<double&(const char*)>&)>& fill) {
  sim::Trace trace(columns);
  std::vector<double> row(columns.size());
  for (std::size_t i = 0; i < rows; ++i) {
    std::fill(row.begin(), row.end(), 0.0);
    const std::function<double&(const char*)> at = [&](const char* name) -> double& {
      const auto it = std::find(columns.begin(), columns.end(), name);
      if (it == columns.end()) throw std::logic_error(std::string("test: no column ") + name);
      return row[static_cast<std::size_t>(it - columns.begin())];
    };
    fill(i, row, at);
    trace.appendRow(row);
  }
  return trace;
}

// A realistic closed-loop run: each joint follows its piecewise-constant reference like a damped
// second-order system with 17 % overshoot (zeta = 0.491), a +1 N m disturbance from `onset`
// pushes the joints off and the integral brings them back; the other columns are consistent with
// those (S = K_D de + K_P e + z, V = 1/2 S^T S, ...), gains vary with e and de like the fuzzy
// scheduler's.
struct SynthRun {
  sim::Trace trace;
  RunInfo info;
};
SynthRun realisticRun(const std::string& case_name, int n = 2, double dt = 0.01,
                      double t_end = 40.0, double speed = 1.0) {
  const double zeta = 0.491;
  const double wd_factor = std::sqrt(1 - zeta * zeta);
  RunInfo info;
  info.case_name = case_name;
  info.controller = "fsmpid";
  info.delta = 0.05;
  struct Edge {
    double t, size;
  };
  std::vector<std::vector<Edge>> edges(n);
  for (int k = 0; k < n; ++k) {
    if (case_name == "pulse") {
      edges[k] = {{5.0, 0.5}, {25.0, -0.5}};
    } else {
      edges[k] = {{0.0, k == 0 ? 1.0 : 0.5 / k}};
    }
  }
  info.reference_edges =
      case_name == "pulse" ? std::vector<double>{5.0, 25.0} : std::vector<double>{0.0};
  if (case_name == "disturbance") info.disturbance_onset = 20.0;

  const auto rows = static_cast<std::size_t>(std::lround(t_end / dt)) + 1;
  std::vector<double> t(rows);
  for (std::size_t i = 0; i < rows; ++i) t[i] = dt * static_cast<double>(i);
  // Per joint: q, dq, ddq, qd.
  std::vector<std::vector<double>> q(n, std::vector<double>(rows)), dq = q, ddq = q, qd = q;
  for (int k = 0; k < n; ++k) {
    const double wn = speed * (1.5 + 0.3 * k), a = zeta * wn, wd = wn * wd_factor;
    for (std::size_t i = 0; i < rows; ++i) {
      for (const Edge& ed : edges[k]) {
        const double s = t[i] - ed.t;
        if (s < 0) continue;
        const double ex = std::exp(-a * s);
        q[k][i] += ed.size * (1 - ex * (std::cos(wd * s) + a / wd * std::sin(wd * s)));
        dq[k][i] += ed.size * wn * wn / wd * ex * std::sin(wd * s);
        ddq[k][i] += ed.size * wn * wn / wd * ex * (wd * std::cos(wd * s) - a * std::sin(wd * s));
        qd[k][i] += ed.size;
      }
      if (info.disturbance_onset && t[i] >= *info.disturbance_onset) {
        const double s = t[i] - *info.disturbance_onset, b = 0.8, c = 0.04;
        q[k][i] += c * s * std::exp(-b * s);
        dq[k][i] += c * (1 - b * s) * std::exp(-b * s);
        ddq[k][i] += c * (b * b * s - 2 * b) * std::exp(-b * s);
      }
    }
  }
  std::vector<std::vector<double>> S(n, std::vector<double>(rows)), KP = S, KD = S, KI = S;
  for (int k = 0; k < n; ++k) {
    double z = 0.0;
    for (std::size_t i = 0; i < rows; ++i) {
      const double e = qd[k][i] - q[k][i], de = -dq[k][i];
      const double kpn = 0.72 - 0.6 * std::abs(e) / (1 + std::abs(e));
      const double kdn = 0.25 + 0.45 * std::exp(-std::abs(de));
      const double alpha = 1.75 + 0.9 * (1 - std::exp(-5 * std::abs(e)));
      KP[k][i] = 4 + 8 * kpn;
      KD[k][i] = 2 + 4 * kdn;
      KI[k][i] = KP[k][i] * KP[k][i] / (alpha * KD[k][i]);
      if (i > 0) z += 0.5 * dt * (KI[k][i] * e + KI[k][i - 1] * (qd[k][i - 1] - q[k][i - 1]));
      S[k][i] = KD[k][i] * de + KP[k][i] * e + z;
    }
    // With no gravity or friction the torque at rest is zero, so S returns to zero (through the
    // overshoot in the real loop); here the integral's end value is faded out instead. After a
    // disturbance S settles near -(d - k2) / k1 = -0.9.
    std::size_t settled = rows - 1;  // the last sample before a disturbance
    if (info.disturbance_onset)
      settled = static_cast<std::size_t>(std::lround(*info.disturbance_onset / dt)) - 1;
    const double z_end = S[k][settled];
    for (std::size_t i = 0; i < rows; ++i) {
      S[k][i] -= z_end * (1 - std::exp(-t[i] / 1.5));
      if (info.disturbance_onset && t[i] >= *info.disturbance_onset)
        S[k][i] -= 0.9 * (1 - std::exp(-2 * (t[i] - *info.disturbance_onset)));
    }
  }
  const auto rate = [&](const std::vector<double>& x, std::size_t i) {
    if (i == 0) return (x[1] - x[0]) / dt;
    if (i + 1 == rows) return (x[i] - x[i - 1]) / dt;
    return (x[i + 1] - x[i - 1]) / (2 * dt);
  };
  std::vector<double> V(rows), VM(rows);
  for (std::size_t i = 0; i < rows; ++i)
    for (int k = 0; k < n; ++k) {
      V[i] += 0.5 * S[k][i] * S[k][i];
      const double s = S[k][i] / KD[k][i];
      VM[i] += 0.5 * (3.0 / (1 + k)) * s * s;
    }

  SynthRun run{sim::Trace(sim::closedLoopTraceColumns(n)), info};
  const auto cols = sim::closedLoopTraceColumns(n);
  std::vector<double> row(cols.size());
  const auto set = [&](const std::string& name, double v) {
    row[static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin())] = v;
  };
  for (std::size_t i = 0; i < rows; ++i) {
    std::fill(row.begin(), row.end(), 0.0);
    set("t", t[i]);
    double yaw = 0.0, ke = 0.0, dv = 0.0;
    for (int k = 0; k < n; ++k) {
      const std::string j = std::to_string(k + 2);
      const double m = 3.0 / (1 + k);
      const bool on = info.disturbance_onset && t[i] >= *info.disturbance_onset;
      const double dist = on ? 1.0 : 0.0;
      const double comp = on ? -(1 - std::exp(-2 * (t[i] - *info.disturbance_onset))) : 0.0;
      set("q" + j, q[k][i]);
      set("dq" + j, dq[k][i]);
      set("tau" + j, m * ddq[k][i] + 0.2 * dq[k][i] + comp + dist);
      set("u" + j, m * ddq[k][i] + 0.2 * dq[k][i] + comp);
      set("qd" + j, qd[k][i]);
      set("e" + j, qd[k][i] - q[k][i]);
      set("de" + j, -dq[k][i]);
      set("S" + j, S[k][i]);
      set("Kp" + j, KP[k][i]);
      set("Kd" + j, KD[k][i]);
      set("Ki" + j, KI[k][i]);
      set("dist" + j, dist);
      yaw -= (0.6 / (1 + k)) * q[k][i];
      ke += 0.5 * m * dq[k][i] * dq[k][i];
      dv += S[k][i] * rate(S[k], i);
    }
    set("base_yaw", yaw);
    set("base_qw", std::cos(yaw / 2));
    set("base_qz", std::sin(yaw / 2));
    double angle = yaw, x = 0.6 * std::cos(yaw), y = 0.6 * std::sin(yaw);
    for (int k = 0; k < n; ++k) {
      angle += q[k][i];
      x += (1.0 - 0.2 * k) * std::cos(angle);
      y += (1.0 - 0.2 * k) * std::sin(angle);
    }
    set("ee_x", x);
    set("ee_y", y);
    set("ke", ke);
    set("V", V[i]);
    set("dV", dv);
    set("VM", VM[i]);
    set("dVM", rate(VM, i));
    run.trace.appendRow(row);
  }
  return run;
}

// S2 = 0.2 exp(-t) cos(5t), S3 = 0, dV = S2 dS2/dt, dVM = sin(2t) on [0, 10] at dt.
sim::Trace analyticTrace(double dt) {
  const auto rows = static_cast<std::size_t>(std::lround(10.0 / dt)) + 1;
  return makeTrace(sim::closedLoopTraceColumns(2), rows, [&](std::size_t i, auto&, const auto& at) {
    const double t = dt * static_cast<double>(i);
    const double s = 0.2 * std::exp(-t) * std::cos(5 * t);
    const double ds = 0.2 * std::exp(-t) * (-std::cos(5 * t) - 5 * std::sin(5 * t));
    at("t") = t;
    at("S2") = s;
    at("dV") = s * ds;
    at("V") = 0.5 * s * s;
    at("dVM") = std::sin(2 * t);
  });
}

// Where dV/dt = S2 dS2/dt > 0 for the trace above: 5t in (pi/2 + k pi, pi - atan(1/5) + k pi).
std::vector<Interval> analyticDvPositive(double t_end) {
  std::vector<Interval> out;
  for (int k = 0;; ++k) {
    const double a = (kPi / 2 + k * kPi) / 5, b = (kPi - std::atan(0.2) + k * kPi) / 5;
    if (a >= t_end) break;
    out.push_back({a, std::min(b, t_end)});
  }
  return out;
}

// Colour tests on the rendered image.
bool blueTinted(const graphics::raster::Rgba8& p) {
  return p.b > p.r + 15;
}
bool vermillionTinted(const graphics::raster::Rgba8& p) {
  return p.r > p.b + 15;
}
bool neutral(const graphics::raster::Rgba8& p) {
  return std::abs(int(p.r) - int(p.b)) < 8 && std::abs(int(p.g) - int(p.b)) < 8;
}

class RunFiguresTest : public ::testing::Test {
 protected:
  graphics::plot::Fonts fonts;
};

TEST(PositiveIntervals, CrossingsInterpolatedAndRunsAtTheEnds) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  auto iv = positiveIntervals(t, {-1, 1, 1, -3, -1, -1});
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_DOUBLE_EQ(iv[0].t0, 0.5);
  EXPECT_DOUBLE_EQ(iv[0].t1, 2.25);
  iv = positiveIntervals(t, {2, -2, 0, 1, 0, 3});
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_DOUBLE_EQ(iv[0].t0, 0.0);  // positive from the first sample
  EXPECT_DOUBLE_EQ(iv[0].t1, 0.5);
  EXPECT_DOUBLE_EQ(iv[1].t0, 2.0);  // 0 is not positive: from the zero sample
  EXPECT_DOUBLE_EQ(iv[1].t1, 5.0);  // [2, 4] and [4, 5] touch: one interval, to the last sample
  // Merging across gaps up to min_gap.
  iv = positiveIntervals(t, {2, -2, -2, 1, -1, 3}, 0.5);
  ASSERT_EQ(iv.size(), 3u);
  EXPECT_DOUBLE_EQ(iv[1].t0, 2.0 + 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(iv[1].t1, 3.5);
  EXPECT_DOUBLE_EQ(iv[2].t0, 4.25);
  EXPECT_DOUBLE_EQ(iv[2].t1, 5.0);
  iv = positiveIntervals(t, {2, -2, -2, 1, -1, 3}, 0.75);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_DOUBLE_EQ(iv[1].t0, 2.0 + 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(iv[1].t1, 5.0);
  // NaN is not positive and gives no interpolation.
  iv = positiveIntervals(t, {NAN, 1, NAN, -1, 1, 1});
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_DOUBLE_EQ(iv[0].t0, 1.0);
  EXPECT_DOUBLE_EQ(iv[0].t1, 1.0);
  EXPECT_DOUBLE_EQ(iv[1].t0, 3.5);
  EXPECT_TRUE(positiveIntervals(t, {0, 0, -1, 0, -2, 0}).empty());
  EXPECT_THROW(positiveIntervals(t, {1, 2}), std::invalid_argument);
  EXPECT_THROW(positiveIntervals({0, 2, 1}, {1, 2, 3}), std::invalid_argument);
}

TEST_F(RunFiguresTest, LyapunovRateSpansMatchTheAnalyticIntervals) {
  const double dt = 0.001;
  const sim::Trace trace = analyticTrace(dt);
  const graphics::plot::Figure f = runFigure(RunFigure::LyapunovRate, trace, {});
  ASSERT_EQ(f.panels.size(), 2u);
  // Shaded where V rises as the metrics count it: dV/dt above 1e-6 of max V (0.02) per second,
  // 2e-8. Up to t = 5 s that threshold moves the analytic intervals' ends by under dt; past
  // t = 8.1 s, |dV/dt| <= 0.204 e^-2t stays under it and nothing is shaded.
  const auto expected = analyticDvPositive(5.0);
  ASSERT_EQ(expected.size(), 8u);
  const auto& spans = f.panels[0].spans;
  ASSERT_GT(spans.size(), expected.size());
  ASSERT_LT(spans.size(), analyticDvPositive(10.0).size());
  EXPECT_LT(spans.back().x1, 8.1);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(spans[k].x0, expected[k].t0, dt) << "span " << k;
    EXPECT_NEAR(spans[k].x1, expected[k].t1, dt) << "span " << k;
    EXPECT_EQ(spans[k].name, "V rising");
  }
  // dVM = sin(2t) > 0 on (k pi, k pi + pi/2) for even k... i.e. (0, pi/2), (pi, 3pi/2), ...
  const auto& mspans = f.panels[1].spans;
  ASSERT_EQ(mspans.size(), 4u);  // (0, pi/2), (pi, 3pi/2), (2pi, 5pi/2), (3pi, 7pi/2)
  for (std::size_t k = 0; k < mspans.size(); ++k) {
    EXPECT_NEAR(mspans[k].x0, k * kPi, dt);
    EXPECT_NEAR(mspans[k].x1, std::min(10.0, k * kPi + kPi / 2), dt);
  }

  // The spans are drawn: tinted in the middle of each positive interval, not in the middle of
  // each gap (checked on a row of the plot away from the line, the grid and the zero line).
  const graphics::plot::FigureLayout l = graphics::plot::layoutFigure(f, fonts);
  const graphics::raster::Image img =
      graphics::raster::decodePng(graphics::plot::renderPng(f, fonts, 2.0));
  const auto& pl = l.panels[0];
  const auto& dv = trace.column("dV");
  const auto rowFor = [&](double t) {
    const double line_y = pl.y(dv[static_cast<std::size_t>(std::lround(t / dt))]);
    for (double y = pl.plot.y + 4; y < pl.plot.bottom() - 4; y += 1.0) {
      bool clear = std::abs(y - line_y) > 5 && std::abs(y - pl.y(0.0)) > 3;
      for (double v : pl.y_axis.ticks.values) clear = clear && std::abs(y - pl.y(v)) > 3;
      if (clear) return static_cast<int>(std::lround(2 * y));
    }
    return -1;
  };
  for (std::size_t k = 0; k + 1 < expected.size(); ++k) {
    const double inside = (expected[k].t0 + expected[k].t1) / 2;
    const double gap = (expected[k].t1 + expected[k + 1].t0) / 2;
    for (double tm : {inside, gap}) {
      const int row = rowFor(tm);
      ASSERT_GE(row, 0);
      const auto px = img.at(static_cast<int>(std::lround(2 * pl.x(tm))), row);
      if (tm == inside)
        EXPECT_TRUE(vermillionTinted(px)) << "t = " << tm;
      else
        EXPECT_TRUE(neutral(px)) << "t = " << tm;
    }
  }
}

TEST_F(RunFiguresTest, TheRoundingOfAConstantVIsNotShaded) {
  // V held at 0.01 (a converged run), its rate the integrator's rounding, +-1e-15 alternately:
  // well under 1e-6 of V per second, so V does not rise anywhere.
  const sim::Trace trace =
      makeTrace(sim::closedLoopTraceColumns(2), 1001, [&](std::size_t i, auto&, const auto& at) {
        at("t") = 0.01 * static_cast<double>(i);
        at("V") = 0.01;
        at("dV") = i % 2 ? 1e-15 : -1e-15;
        at("VM") = 0.02;
        at("dVM") = i % 2 ? 3e-15 : -3e-15;
      });
  const graphics::plot::Figure f = runFigure(RunFigure::LyapunovRate, trace, {});
  EXPECT_TRUE(f.panels[0].spans.empty());
  EXPECT_TRUE(f.panels[1].spans.empty());
}

TEST_F(RunFiguresTest, BoundaryBandIsAtPlusMinusDelta) {
  const sim::Trace trace = analyticTrace(0.001);
  RunInfo info;
  info.delta = 0.05;
  const graphics::plot::Figure f = runFigure(RunFigure::SlidingSurface, trace, info);
  ASSERT_EQ(f.panels.size(), 3u);  // S2, S3, |S| on a log axis
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(f.panels[i].bands.size(), 1u);
    EXPECT_EQ(f.panels[i].bands[0].y0, -0.05);
    EXPECT_EQ(f.panels[i].bands[0].y1, 0.05);
  }
  // The last panel: |S2|, |S3| (all 0 here: nothing drawn) and delta, on a log axis.
  const graphics::plot::Panel& mag = f.panels[2];
  EXPECT_EQ(mag.y.scale, graphics::plot::Scale::Log);
  ASSERT_EQ(mag.lines.size(), 3u);
  for (std::size_t i = 0; i < trace.rowCount(); i += 97)
    EXPECT_EQ(mag.lines[0].y[i], std::abs(trace.column("S2")[i]));
  EXPECT_EQ(mag.lines[2].y, (std::vector<double>{0.05, 0.05}));
  const graphics::plot::FigureLayout l = graphics::plot::layoutFigure(f, fonts);
  const graphics::raster::Image img =
      graphics::raster::decodePng(graphics::plot::renderPng(f, fonts, 2.0));
  {
    // |S2| at t = 0.6 s is 0.2 exp(-0.6) |cos 3| = 0.10866: the blue line passes within 2 px
    // of its log-mapped point.
    const auto& pl = l.panels[2];
    const double v = 0.2 * std::exp(-0.6) * std::abs(std::cos(3.0));
    const int cx = static_cast<int>(std::lround(2 * pl.x(0.6)));
    const int cy = static_cast<int>(std::lround(2 * pl.y(v)));
    EXPECT_NEAR(pl.y(v), pl.y(0.05) + (pl.y(0.5) - pl.y(0.05)) * std::log10(v / 0.05), 1e-9);
    bool found = false;
    for (int dy = -4; dy <= 4 && !found; ++dy)
      for (int dx = -4; dx <= 4 && !found; ++dx) found = blueTinted(img.at(cx + dx, cy + dy));
    EXPECT_TRUE(found) << "no |S2| line near its point at t = 0.6 s";
  }
  // Panel of S2 at t = 0.05 s (S2 = 0.18, far above the band): down the column, the pixels
  // within +-2 delta are tinted inside the band and neutral outside it.
  for (std::size_t panel : {0u}) {
    const auto& pl = l.panels[panel];
    const int col = static_cast<int>(std::lround(2 * pl.x(0.05)));
    const double top = pl.y(0.05), bottom = pl.y(-0.05);
    int tinted = 0, inside_rows = 0;
    for (int row = static_cast<int>(2 * pl.y(0.1)); row <= static_cast<int>(2 * pl.y(-0.1));
         ++row) {
      const double y = row / 2.0;
      const auto px = img.at(col, row);
      if (y < top - 1.5 || y > bottom + 1.5) {
        EXPECT_FALSE(blueTinted(px)) << "panel " << panel << " row " << row;
      } else if (y > top + 1.5 && y < bottom - 1.5) {
        ++inside_rows;
        tinted += blueTinted(px);
      }
    }
    ASSERT_GT(inside_rows, 10);
    EXPECT_GT(tinted, inside_rows * 8 / 10) << "panel " << panel;
  }
}

TEST_F(RunFiguresTest, FiguresHaveTheExpectedPanelsSeriesAndLabels) {
  const SynthRun run = realisticRun("disturbance");
  const graphics::plot::Figure gains = runFigure(RunFigure::Gains, run.trace, run.info);
  ASSERT_EQ(gains.panels.size(), 2u);
  EXPECT_EQ(gains.panels[0].title, "joint 2");
  EXPECT_EQ(gains.panels[1].title, "joint 3");
  for (const auto& p : gains.panels) {
    ASSERT_EQ(p.lines.size(), 3u);
    EXPECT_EQ(p.lines[0].name, "K_P (1/s)");
    EXPECT_EQ(p.lines[1].name, "K_D (1)");
    EXPECT_EQ(p.lines[2].name, "K_I (1/s\u00B2)");
  }
  EXPECT_EQ(gains.panels[1].lines[2].y, run.trace.column("Ki3"));
  RunInfo pid = run.info;
  pid.controller = "pid";
  EXPECT_EQ(runFigure(RunFigure::Gains, run.trace, pid).panels[0].lines[0].name, "K_P (N m/rad)");

  const graphics::plot::Figure traj = runFigure(RunFigure::Trajectory, run.trace, run.info);
  ASSERT_EQ(traj.panels.size(), 2u);
  EXPECT_EQ(traj.panels[0].lines[0].name, "desired");
  EXPECT_EQ(traj.panels[0].lines[0].y, run.trace.column("qd2"));
  EXPECT_EQ(traj.panels[1].lines[1].y, run.trace.column("q3"));
  EXPECT_EQ(traj.panels[1].y.label, "joint angle q\u2083 (rad)");

  // Reference edges inside the run are marked (labelled on the top panel only).
  const SynthRun pulse = realisticRun("pulse");
  const graphics::plot::Figure ptraj = runFigure(RunFigure::Trajectory, pulse.trace, pulse.info);
  ASSERT_EQ(ptraj.panels[0].markers.size(), 2u);
  EXPECT_EQ(ptraj.panels[0].markers[0].x, 5.0);
  EXPECT_EQ(ptraj.panels[0].markers[1].x, 25.0);
  EXPECT_FALSE(ptraj.panels[0].markers[0].label.empty());
  EXPECT_TRUE(ptraj.panels[1].markers[0].label.empty());

  const graphics::plot::Figure torque = runFigure(RunFigure::Torque, run.trace, run.info);
  ASSERT_EQ(torque.panels[0].lines.size(), 2u);  // torque and the disturbance
  EXPECT_EQ(torque.panels[0].lines[1].name, "disturbance d\u2082");
  // The controller's torque u and the disturbance beside it, not the applied u + d.
  EXPECT_EQ(torque.panels[0].lines[0].name, "controller torque u\u2082");
  EXPECT_EQ(torque.panels[0].lines[0].y, run.trace.column("u2"));
  EXPECT_EQ(torque.panels[0].lines[1].y, run.trace.column("dist2"));
  EXPECT_NE(run.trace.column("u2"), run.trace.column("tau2"));
  const auto onset = std::find_if(torque.panels[0].markers.begin(), torque.panels[0].markers.end(),
                                  [](const graphics::plot::VMarker& m) { return m.x == 20.0; });
  EXPECT_NE(onset, torque.panels[0].markers.end());
  // No disturbance column values: no disturbance series.
  EXPECT_EQ(runFigure(RunFigure::Torque, pulse.trace, pulse.info).panels[0].lines.size(), 1u);

  const graphics::plot::Figure lyap = runFigure(RunFigure::Lyapunov, run.trace, run.info);
  ASSERT_EQ(lyap.panels.size(), 2u);
  EXPECT_EQ(lyap.panels[0].lines[0].y, run.trace.column("V"));
  EXPECT_EQ(lyap.panels[1].lines[0].y, run.trace.column("VM"));
  EXPECT_EQ(lyap.panels[1].y.label, "V_M (J)");

  const graphics::plot::Figure dist = runFigure(RunFigure::Disturbance, run.trace, run.info);
  ASSERT_EQ(dist.panels.size(), 2u);
  for (const auto& p : dist.panels) {
    EXPECT_GE(p.lines[0].x.front(), 18.0);
    EXPECT_NEAR(p.lines[0].x.front(), 18.0, 1e-9);
    EXPECT_EQ(p.markers.at(0).x, 20.0);
  }
  const graphics::plot::FigureLayout dl = graphics::plot::layoutFigure(dist, fonts);
  EXPECT_DOUBLE_EQ(dl.panels[1].x_axis.min, 18.0);
  EXPECT_DOUBLE_EQ(dl.panels[1].x_axis.max, 40.0);

  const graphics::plot::Figure phase = runFigure(RunFigure::PhasePortrait, run.trace, run.info);
  ASSERT_EQ(phase.panels.size(), 2u);
  ASSERT_EQ(phase.panels[0].markers.size(), 7u);
  ASSERT_EQ(phase.panels[0].hlines.size(), 7u);
  for (int k = 0; k <= 6; ++k) {
    EXPECT_NEAR(phase.panels[0].markers[k].x, -1.0 + k / 3.0, 1e-15);
    EXPECT_NEAR(phase.panels[0].hlines[k].y, -1.0 + k / 3.0, 1e-15);
  }
  EXPECT_EQ(phase.panels[0].markers[3].label, "ZO");
  EXPECT_EQ(phase.panels[1].lines[0].x, run.trace.column("e3"));
  EXPECT_EQ(phase.panels[1].lines[0].y, run.trace.column("de3"));

  EXPECT_TRUE(runFigure(RunFigure::EndEffectorPath, run.trace, run.info).panels[0].equal_aspect);

  // Every figure: a title naming it, a unit on every y label and on the x label(s).
  for (RunFigure which : allRunFigures()) {
    // The run has neither: ExternalWrenchFigure below, and EndEffectorError in TaskFiguresTest.
    if (which == RunFigure::ExternalWrench || which == RunFigure::EndEffectorError) {
      EXPECT_FALSE(hasFigure(which, run.trace, run.info));
      continue;
    }
    const graphics::plot::Figure fig = runFigure(which, run.trace, run.info);
    SCOPED_TRACE(figureStem(which));
    EXPECT_FALSE(fig.title.empty());
    const std::string stem = figureStem(which);
    if (stem.rfind("fig", 0) == 0) {
      EXPECT_EQ(fig.title.rfind("Fig. " + std::to_string(std::stoi(stem.substr(3, 2))) + ":", 0),
                0u)
          << fig.title;
    }
    EXPECT_NE(fig.title.find("disturbance, fsmpid"), std::string::npos) << fig.title;
    for (std::size_t i = 0; i < fig.panels.size(); ++i) {
      const auto& p = fig.panels[i];
      EXPECT_NE(p.y.label.find('('), std::string::npos) << "panel " << i << ": " << p.y.label;
      if (!fig.share_x || i + 1 == fig.panels.size()) {
        EXPECT_NE(p.x.label.find('('), std::string::npos) << "panel " << i << ": " << p.x.label;
      }
    }
  }
}

TEST_F(RunFiguresTest, JointsComeFromTheTrace) {
  const SynthRun three = realisticRun("step", 3, 0.02, 10.0);
  EXPECT_EQ(traceJoints(three.trace), (std::vector<int>{2, 3, 4}));
  const graphics::plot::Figure e = runFigure(RunFigure::Error, three.trace, three.info);
  ASSERT_EQ(e.panels.size(), 3u);
  EXPECT_EQ(e.panels[2].y.label, "error e\u2084 (rad)");
  EXPECT_EQ(e.panels[2].lines[0].y, three.trace.column("e4"));
  EXPECT_EQ(runFigure(RunFigure::Gains, three.trace, three.info).panels.size(), 3u);
  EXPECT_EQ(runFigure(RunFigure::SlidingSurface, three.trace, three.info).panels.size(), 4u);
  // |S2|, |S3|, |S4| and the line at delta.
  EXPECT_EQ(runFigure(RunFigure::SlidingSurface, three.trace, three.info).panels[3].lines.size(),
            4u);
  EXPECT_EQ(runFigure(RunFigure::PhasePortrait, three.trace, three.info).panels.size(), 3u);

  // Joints are consecutive from 2.
  const sim::Trace gap = makeTrace({"t", "q2", "q4", "e2", "e4"}, 3, [](auto, auto&, auto&) {});
  EXPECT_EQ(traceJoints(gap), (std::vector<int>{2}));
  EXPECT_EQ(runFigure(RunFigure::Error, gap, {}).panels.size(), 1u);
}

TEST_F(RunFiguresTest, MissingColumnsAreNamed) {
  // An open-loop trace: joint states and torques, no controller columns.
  std::vector<std::string> cols = sim::closedLoopTraceColumns(2);
  cols.resize(static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "qd2") - cols.begin()));
  const sim::Trace open = makeTrace(cols, 50, [](std::size_t i, auto&, const auto& at) {
    at("t") = 0.1 * static_cast<double>(i);
    at("ee_x") = 1.0 + 0.01 * static_cast<double>(i);
    at("ee_y") = 0.5;
  });
  try {
    runFigure(RunFigure::SlidingSurface, open, {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'S2'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Fig. 12"), std::string::npos) << e.what();
  }
  EXPECT_EQ(missingColumns(RunFigure::SlidingSurface, open),
            (std::vector<std::string>{"S2", "S3"}));
  EXPECT_EQ(missingColumns(RunFigure::Gains, open),
            (std::vector<std::string>{"Kp2", "Kd2", "Ki2", "Kp3", "Kd3", "Ki3"}));
  EXPECT_EQ(missingColumns(RunFigure::Lyapunov, open), (std::vector<std::string>{"V", "VM"}));
  EXPECT_TRUE(missingColumns(RunFigure::Torque, open).empty());
  EXPECT_FALSE(hasFigure(RunFigure::SlidingSurface, open, {}));
  EXPECT_TRUE(hasFigure(RunFigure::EndEffectorPath, open, {}));
  std::vector<std::string> drawn;
  for (RunFigure which : allRunFigures()) {
    SCOPED_TRACE(figureStem(which));
    RunInfo info;
    info.disturbance_onset = 2.0;
    if (!hasFigure(which, open, info)) {
      EXPECT_THROW(runFigure(which, open, info), std::invalid_argument);
      continue;
    }
    // What can be drawn is drawn from the trace's columns, on plot areas inside the page.
    const graphics::plot::Figure f = runFigure(which, open, info);
    const graphics::plot::FigureLayout l = graphics::plot::layoutFigure(f, fonts);
    ASSERT_FALSE(f.panels.empty());
    for (std::size_t i = 0; i < f.panels.size(); ++i) {
      ASSERT_FALSE(f.panels[i].lines.empty()) << "panel " << i;
      for (const auto& line : f.panels[i].lines)
        EXPECT_TRUE(std::any_of(open.columns().begin(), open.columns().end(),
                                [&](const std::string& c) { return open.column(c) == line.y; }))
            << "panel " << i << " line '" << line.name << "' is no column of the trace";
      const graphics::plot::Rect& r = l.panels[i].plot;
      EXPECT_GT(r.w, 200.0) << "panel " << i;
      EXPECT_GT(r.h, 100.0) << "panel " << i;
      EXPECT_GT(r.x, 0.0);
      EXPECT_GT(r.y, 0.0);
      EXPECT_LT(r.right(), l.width);
      EXPECT_LT(r.bottom(), l.height);
    }
    drawn.push_back(figureStem(which));
  }
  EXPECT_EQ(drawn,
            (std::vector<std::string>{"fig11-torque", "base-attitude", "end-effector-path"}));
  EXPECT_THROW(runFigure(RunFigure::LyapunovRate, open, {}), std::invalid_argument);

  // A closed-loop trace without a disturbance onset has no Fig. 15.
  const SynthRun step = realisticRun("step", 2, 0.05, 10.0);
  EXPECT_TRUE(missingColumns(RunFigure::Disturbance, step.trace).empty());
  EXPECT_FALSE(hasFigure(RunFigure::Disturbance, step.trace, step.info));
  try {
    runFigure(RunFigure::Disturbance, step.trace, step.info);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("disturbance onset"), std::string::npos) << e.what();
  }

  // No joints at all, only an end-effector path from (0, 1) to (1, 0.5).
  const sim::Trace none =
      makeTrace({"t", "ee_x", "ee_y"}, 3, [](std::size_t i, auto&, const auto& at) {
        at("t") = static_cast<double>(i);
        at("ee_x") = 0.5 * static_cast<double>(i);
        at("ee_y") = 1.0 - 0.25 * static_cast<double>(i);
      });
  EXPECT_THROW(traceJoints(none), std::invalid_argument);
  EXPECT_EQ(missingColumns(RunFigure::Error, none), (std::vector<std::string>{"q2"}));
  try {
    runFigure(RunFigure::Error, none, {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'q2'"), std::string::npos) << e.what();
  }
  // The end-effector path needs no joints: one panel, the path with its start and end marked,
  // axes that hold it, one data unit as long across as up.
  const graphics::plot::Figure path = runFigure(RunFigure::EndEffectorPath, none, {});
  ASSERT_EQ(path.panels.size(), 1u);
  const graphics::plot::Panel& pp = path.panels[0];
  ASSERT_EQ(pp.lines.size(), 1u);
  EXPECT_EQ(pp.lines[0].x, none.column("ee_x"));
  EXPECT_EQ(pp.lines[0].y, none.column("ee_y"));
  ASSERT_EQ(pp.points.size(), 2u);
  EXPECT_EQ(pp.points[0].name, "start");
  EXPECT_EQ(pp.points[0].x, std::vector<double>{0.0});
  EXPECT_EQ(pp.points[0].y, std::vector<double>{1.0});
  EXPECT_EQ(pp.points[1].name, "end");
  EXPECT_EQ(pp.points[1].x, std::vector<double>{1.0});
  EXPECT_EQ(pp.points[1].y, std::vector<double>{0.5});
  EXPECT_EQ(pp.x.label, "x (m)");
  EXPECT_EQ(pp.y.label, "y (m)");
  const graphics::plot::FigureLayout pl = graphics::plot::layoutFigure(path, fonts);
  const auto& a = pl.panels[0];
  EXPECT_LE(a.x_axis.min, 0.0);
  EXPECT_GE(a.x_axis.max, 1.0);
  EXPECT_LE(a.y_axis.min, 0.5);
  EXPECT_GE(a.y_axis.max, 1.0);
  EXPECT_NEAR(std::abs(a.x(1.0) - a.x(0.0)), std::abs(a.y(1.0) - a.y(0.0)), 1e-9);
  EXPECT_GT(std::abs(a.x(1.0) - a.x(0.0)), 50.0);  // not a collapsed axis
}

TEST_F(RunFiguresTest, ComparisonAndBars) {
  const SynthRun a = realisticRun("step", 2, 0.05, 20.0);
  SynthRun b = realisticRun("step", 2, 0.02, 20.0);  // another time grid
  const std::vector<LabeledTrace> runs = {{"fsmpid", &a.trace}, {"pid", &b.trace}};
  const graphics::plot::Figure f = comparisonFigure(runs, "e", "step");
  ASSERT_EQ(f.panels.size(), 2u);
  ASSERT_EQ(f.panels[0].lines.size(), 2u);
  EXPECT_EQ(f.panels[0].lines[0].name, "fsmpid");
  EXPECT_EQ(f.panels[0].lines[1].name, "pid");
  EXPECT_EQ(f.panels[1].lines[1].y, b.trace.column("e3"));
  EXPECT_EQ(f.panels[1].y.label, "error e\u2083 (rad)");
  EXPECT_EQ(comparisonFigure(runs, "V", "step").panels.size(), 1u);
  EXPECT_THROW(comparisonFigure(runs, "nope", "step"), std::invalid_argument);
  EXPECT_THROW(comparisonFigure({}, "e", "step"), std::invalid_argument);
  const sim::Trace bare = makeTrace({"t", "q2", "q3"}, 3, [](auto, auto&, auto&) {});
  try {
    comparisonFigure({{"fsmpid", &a.trace}, {"open", &bare}}, "e", "step");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'open' has no column 'e2'"), std::string::npos)
        << e.what();
  }

  MetricTable t;
  t.metric = "IAE of joint 2";
  t.symbol = "IAE\u2082";
  t.unit = "rad s";
  t.cases = {"pulse", "step", "disturbance"};
  t.controllers = {"fsmpid", "smpid", "pid", "ctc"};
  t.values = {{0.5, 0.4, 0.45}, {0.6, 0.5, 0.7}, {0.9, 0.8, 1.1}, {0.3, NAN, 0.35}};
  const graphics::plot::Figure bars = metricBarsFigure(t);
  ASSERT_EQ(bars.panels.size(), 1u);
  ASSERT_TRUE(bars.panels[0].bars.has_value());
  EXPECT_EQ(bars.panels[0].bars->categories, t.cases);
  ASSERT_EQ(bars.panels[0].bars->series.size(), 4u);
  EXPECT_EQ(bars.panels[0].bars->series[2].name, "pid");
  EXPECT_EQ(bars.panels[0].bars->series[2].values, t.values[2]);
  EXPECT_EQ(bars.panels[0].y.label, "IAE\u2082 (rad s)");
  EXPECT_EQ(bars.title, "IAE of joint 2 by case and controller");
  MetricTable bad = t;
  bad.values[1].pop_back();
  EXPECT_THROW(metricBarsFigure(bad), std::invalid_argument);
  bad = t;
  bad.values.pop_back();
  EXPECT_THROW(metricBarsFigure(bad), std::invalid_argument);
}

TEST_F(RunFiguresTest, BarsTakeALogAxisOnlyWhereTheValuesSpanMoreThanTwoDecades) {
  const auto table = [](std::vector<std::vector<double>> values) {
    MetricTable t;
    t.metric = "IAE";
    t.cases = {"joint 2", "joint 3"};
    t.controllers.assign(values.size(), "law");
    t.values = std::move(values);
    return t;
  };
  using graphics::plot::Scale;
  // 0.5 to 40: under two decades.
  EXPECT_EQ(barValueAxis({table({{0.5, 40.0}})}).scale, Scale::Linear);
  // 0.01 to 40 across two panels: log.
  EXPECT_EQ(barValueAxis({table({{0.5, 40.0}}), table({{0.01, 1.0}})}).scale, Scale::Log);
  // A zero among decades: symlog, linear up to the smallest positive value.
  const graphics::plot::Axis zero = barValueAxis({table({{0.0, 40.0}, {0.01, NAN}})});
  EXPECT_EQ(zero.scale, Scale::SymLog);
  EXPECT_EQ(zero.linear_width, 0.01);
  // An exact law's 1e-13 beside 2.0: the axis stops six decades under the largest value.
  const graphics::plot::Axis exact = barValueAxis({table({{1e-13, 2.0}})});
  EXPECT_EQ(exact.scale, Scale::SymLog);
  EXPECT_DOUBLE_EQ(*exact.linear_width, 2e-6);
  // Several panels: one figure, a panel a table, titled by its group, one legend.
  MetricTable a = table({{0.5, 40.0}}), b = table({{0.01, 1.0}});
  a.group = "ur5-step";
  b.group = "ur5-disturbance";
  const graphics::plot::Figure f = metricBarsFigure({a, b});
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[1].title, "ur5-disturbance");
  EXPECT_EQ(f.panels[0].y.scale, Scale::Log);
  EXPECT_EQ(f.panels[1].legend, graphics::plot::LegendPlacement::Hidden);
  EXPECT_EQ(f.title, "IAE by joint and controller");
  EXPECT_THROW(metricBarsFigure(std::vector<MetricTable>{}), std::invalid_argument);
}

TEST_F(RunFiguresTest, UserTextInTitlesAndLegendsIsDrawnSafely) {
  // Case and controller names come from user files: invalid UTF-8 must not stop the drawing.
  // What is laid out and drawn is the text with each invalid sequence replaced by U+FFFD, the
  // same pixels as if the file had held U+FFFD there.
  SynthRun run = realisticRun("step", 2, 0.05, 10.0);
  run.info.case_name = "bad\xff case <&>";
  run.info.controller = "ctl\xc3";
  RunInfo clean = run.info;
  clean.case_name = "bad\uFFFD case <&>";
  clean.controller = "ctl\uFFFD";
  const graphics::plot::Figure f = runFigure(RunFigure::Error, run.trace, run.info);
  ASSERT_EQ(f.panels.size(), 2u);

  const graphics::plot::FigureLayout l = graphics::plot::layoutFigure(f, fonts);
  ASSERT_FALSE(l.title_lines.empty());
  std::string title;
  for (const auto& line : l.title_lines) {
    EXPECT_EQ(graphics::raster::sanitizeUtf8(line), line) << "a title line is not valid UTF-8";
    title += (title.empty() ? "" : " ") + line;
  }
  EXPECT_EQ(title, graphics::raster::sanitizeUtf8(f.title));
  EXPECT_NE(title.find("bad\uFFFD case <&>, ctl\uFFFD"), std::string::npos) << title;

  const std::string png = graphics::plot::renderPng(f, fonts);
  EXPECT_TRUE(png ==
              graphics::plot::renderPng(runFigure(RunFigure::Error, run.trace, clean), fonts));
  EXPECT_TRUE(graphics::plot::renderSvg(f, fonts) ==
              graphics::plot::renderSvg(runFigure(RunFigure::Error, run.trace, clean), fonts));
  // ... and the title is drawn: dark text in the band above the first panel.
  const graphics::raster::Image img = graphics::raster::decodePng(png);
  EXPECT_EQ(img.width(), static_cast<int>(std::ceil(2 * l.width)));
  int dark = 0;
  for (int y = 0; y < static_cast<int>(2 * l.panels[0].slot.y); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const graphics::raster::Rgba8 p = img.at(x, y);
      dark += p.r < 120 && p.g < 120 && p.b < 120;
    }
  EXPECT_GT(dark, 200) << "no title drawn";

  // A series label from a user file: in the legend of each panel, drawn sanitized.
  const graphics::plot::Figure c =
      comparisonFigure({{"lab\xfe", &run.trace}}, "tau", run.info.case_name);
  const graphics::plot::FigureLayout cl = graphics::plot::layoutFigure(c, fonts);
  ASSERT_EQ(cl.panels.size(), 2u);
  for (const auto& p : cl.panels) {
    EXPECT_EQ(p.legend_entries.size(), 1u);
    EXPECT_NE(p.legend.placement, graphics::plot::LegendPlacement::Hidden);
  }
  EXPECT_TRUE(graphics::plot::renderPng(c, fonts) ==
              graphics::plot::renderPng(
                  comparisonFigure({{"lab\uFFFD", &run.trace}}, "tau", clean.case_name), fonts));
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(RunFiguresTest, WriteRunFiguresWritesEveryFileTheSameWayTwice) {
  const SynthRun run = realisticRun("disturbance");
  const fs::path base = fs::path(::testing::TempDir()) / "runfigs-write";
  fs::remove_all(base);
  const auto first = writeRunFigures(run.trace, run.info, fonts, base / "a");
  const auto second = writeRunFigures(run.trace, run.info, fonts, base / "b");
  std::vector<std::string> stems;
  for (const auto& w : first) stems.push_back(w.stem);
  EXPECT_EQ(stems,
            (std::vector<std::string>{"fig08-gains", "fig09-trajectory", "fig10-error",
                                      "fig11-torque", "fig12-sliding-surface", "fig13-lyapunov",
                                      "fig14-lyapunov-rate", "fig15-disturbance", "base-attitude",
                                      "end-effector-path", "phase-portrait"}));
  ASSERT_EQ(second.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    const auto& w = first[i];
    EXPECT_EQ(w.png, w.stem + ".png");
    EXPECT_FALSE(w.caption.empty());
    for (const auto& name : {w.png, w.svg, w.pdf}) {
      const std::string x = readFile(base / "a" / name), y = readFile(base / "b" / name);
      EXPECT_GT(x.size(), 1000u) << name;
      EXPECT_TRUE(x == y) << name << " differs between two writes";
    }
    const graphics::raster::Image img = graphics::raster::decodePng(readFile(base / "a" / w.png));
    const graphics::plot::FigureLayout l =
        graphics::plot::layoutFigure(runFigure(allRunFigures()[i], run.trace, run.info), fonts);
    EXPECT_EQ(img.width(), static_cast<int>(std::ceil(2 * l.width))) << w.png;  // 2x
  }
  EXPECT_NE(first[7].caption.find("Fig. 15"), std::string::npos);

  // A step run has everything but Fig. 15.
  const SynthRun step = realisticRun("step", 2, 0.05, 20.0);
  EXPECT_EQ(writeRunFigures(step.trace, step.info, fonts, base / "step").size(), 10u);
  EXPECT_FALSE(fs::exists(base / "step" / "fig15-disturbance.png"));

  // Comparisons and bars.
  MetricTable t;
  t.metric = "IAE of joint 2";
  t.symbol = "IAE\u2082";
  t.unit = "rad s";
  t.cases = {"pulse", "step"};
  t.controllers = {"fsmpid", "pid"};
  t.values = {{0.5, 0.4}, {0.9, 0.8}};
  const auto cmp = writeComparisonFigures({{"fsmpid", &run.trace}, {"pid", &step.trace}}, "step",
                                          {"e", "tau", "S"}, {t}, fonts, base / "cmp");
  std::vector<std::string> cstems;
  for (const auto& w : cmp) {
    cstems.push_back(w.stem);
    for (const auto& name : {w.png, w.svg, w.pdf}) EXPECT_TRUE(fs::exists(base / "cmp" / name));
  }
  EXPECT_EQ(cstems, (std::vector<std::string>{"compare-e", "compare-tau", "compare-s",
                                              "bars-01-iae-of-joint-2"}));
  EXPECT_THROW(
      writeComparisonFigures({{"fsmpid", &run.trace}}, "step", {"nope"}, {}, fonts, base / "cmp2"),
      std::invalid_argument);
}

// Every figure of every case, the comparisons and the bars drawn readably: nothing at the page
// edges, legends in the plot over none of the data, tick labels apart, marker labels apart. The
// PNGs are left in <TempDir>/runfigs-preview for looking at.
class Readable : public RunFiguresTest {};

std::vector<std::pair<std::string, graphics::plot::Figure>> everyFigure() {
  std::vector<std::pair<std::string, graphics::plot::Figure>> out;
  static const SynthRun step = realisticRun("step");
  static const SynthRun pulse = realisticRun("pulse");
  static const SynthRun dist = realisticRun("disturbance");
  for (const SynthRun* r : {&step, &pulse, &dist})
    for (RunFigure which : allRunFigures())
      if (hasFigure(which, r->trace, r->info))
        out.emplace_back(r->info.case_name + "-" + figureStem(which),
                         runFigure(which, r->trace, r->info));
  static sim::Trace slower = [] {
    SynthRun r = realisticRun("step", 2, 0.02, 40.0, 0.7);
    return r.trace;
  }();
  const std::vector<LabeledTrace> runs = {{"fsmpid", &step.trace}, {"smpid", &slower}};
  out.emplace_back("compare-e", comparisonFigure(runs, "e", "step"));
  out.emplace_back("compare-V", comparisonFigure(runs, "V", "step"));
  MetricTable t;
  t.metric = "IAE of joint 2";
  t.symbol = "IAE\u2082";
  t.unit = "rad s";
  t.cases = {"pulse", "step", "disturbance"};
  t.controllers = {"fsmpid", "smpid", "pid", "ctc"};
  t.values = {{0.5, 0.4, 0.45}, {0.6, 0.5, 0.7}, {0.9, 0.8, 1.1}, {0.3, NAN, 0.35}};
  out.emplace_back("bars", metricBarsFigure(t));
  return out;
}

TEST_F(Readable, EveryFigure) {
  const fs::path dir = fs::path(::testing::TempDir()) / "runfigs-preview";
  fs::create_directories(dir);
  const graphics::raster::Measurer m;
  const graphics::raster::TextStyle ts = fonts.at(graphics::plot::style::tickLabel());
  const auto figures = everyFigure();
  EXPECT_EQ(figures.size(), 10u + 10u + 11u + 3u);
  for (const auto& [name, fig] : figures) {
    SCOPED_TRACE(name);
    const graphics::plot::FigureLayout l = graphics::plot::layoutFigure(fig, fonts);
    const std::string png = graphics::plot::renderPng(fig, fonts, 2.0);
    base::writeFileAtomic(dir / (name + ".png"), png);
    const graphics::raster::Image img = graphics::raster::decodePng(png);
    const graphics::raster::Rgba8 white{255, 255, 255, 255};
    bool clean = true;
    for (int x = 0; x < img.width() && clean; ++x)
      for (int y : {0, 1, 2, img.height() - 3, img.height() - 2, img.height() - 1})
        clean = clean && img.at(x, y) == white;
    for (int y = 0; y < img.height() && clean; ++y)
      for (int x : {0, 1, 2, img.width() - 3, img.width() - 2, img.width() - 1})
        clean = clean && img.at(x, y) == white;
    EXPECT_TRUE(clean) << "something drawn at the page edge";
    for (std::size_t i = 0; i < l.panels.size(); ++i) {
      const auto& pl = l.panels[i];
      const auto& p = fig.panels[i];
      EXPECT_GE(pl.y_axis.ticks.values.size(), 2u) << "panel " << i;
      if (pl.x_tick_labels && !pl.x_labels_rotated)
        for (std::size_t k = 1; k < pl.x_axis.ticks.values.size(); ++k) {
          const double gap = pl.x(pl.x_axis.ticks.values[k]) - pl.x(pl.x_axis.ticks.values[k - 1]);
          const double need = (m.text().width(pl.x_axis.labels.labels[k], ts) +
                               m.text().width(pl.x_axis.labels.labels[k - 1], ts)) /
                              2;
          EXPECT_GT(gap, need + 4) << "panel " << i << " x tick labels " << k;
        }
      if (pl.legend.placement != graphics::plot::LegendPlacement::Hidden) {
        const graphics::plot::Rect b = pl.legend.box;
        EXPECT_LE(b.right(), l.width) << "panel " << i;
        if (pl.legend.placement != graphics::plot::LegendPlacement::Outside) {
          for (const auto& s : p.lines)
            for (std::size_t k = 0; k < s.x.size(); ++k)
              ASSERT_FALSE(b.contains({pl.x(s.x[k]), pl.y(s.y[k])}))
                  << "panel " << i << " legend over line point " << k;
        }
      }
      for (std::size_t a = 0; a < pl.marker_labels.size(); ++a)
        for (std::size_t c = a + 1; c < pl.marker_labels.size(); ++c)
          if (pl.marker_labels[a].box.w > 0 && pl.marker_labels[c].box.w > 0) {
            EXPECT_FALSE(pl.marker_labels[a].box.intersects(pl.marker_labels[c].box))
                << "panel " << i << " marker labels " << a << ", " << c;
          }
    }
  }
}

}  // namespace
}  // namespace spacearm::report

namespace spacearm::report {
namespace {

// A unit quaternion (w, x, y, z) of a turn by angle about a unit axis, by hand.
std::array<double, 4> turn(double angle, double ax, double ay, double az) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * ax, s * ay, s * az};
}
// The Hamilton product a b (b applied first).
std::array<double, 4> times(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
RollPitchYaw rpy(const std::array<double, 4>& q) {
  return rollPitchYaw(q[0], q[1], q[2], q[3]);
}

}  // namespace

TEST(Attitude, RollPitchYawOfHandMadeQuaternions) {
  const RollPitchYaw z = rpy(turn(0.7, 0, 0, 1));
  EXPECT_NEAR(z.yaw, 0.7, 1e-15);
  EXPECT_NEAR(z.pitch, 0, 1e-15);
  EXPECT_NEAR(z.roll, 0, 1e-15);
  EXPECT_NEAR(rpy(turn(0.4, 0, 1, 0)).pitch, 0.4, 1e-15);
  EXPECT_NEAR(rpy(turn(-1.1, 1, 0, 0)).roll, -1.1, 1e-15);
  // z-y-x intrinsic: R = Rz(0.5) Ry(-0.3) Rx(0.2), the quaternion product in that order.
  const auto q = times(turn(0.5, 0, 0, 1), times(turn(-0.3, 0, 1, 0), turn(0.2, 1, 0, 0)));
  const RollPitchYaw a = rpy(q);
  EXPECT_NEAR(a.yaw, 0.5, 1e-14);
  EXPECT_NEAR(a.pitch, -0.3, 1e-14);
  EXPECT_NEAR(a.roll, 0.2, 1e-14);
  // The other order is other angles: x-y-z is not what is computed.
  const RollPitchYaw b =
      rpy(times(turn(0.2, 1, 0, 0), times(turn(-0.3, 0, 1, 0), turn(0.5, 0, 0, 1))));
  EXPECT_GT(std::abs(b.yaw - 0.5), 1e-3);
  // -q is the same rotation; a scaled q is normalised first.
  const RollPitchYaw c = rollPitchYaw(-2 * q[0], -2 * q[1], -2 * q[2], -2 * q[3]);
  EXPECT_NEAR(c.yaw, 0.5, 1e-14);
  EXPECT_NEAR(c.pitch, -0.3, 1e-14);
  EXPECT_NEAR(c.roll, 0.2, 1e-14);
  // The rotation angle: 0.9 rad about (1, 2, 2) / 3, either sign of q; 2.5 rad about z.
  const auto r = turn(0.9, 1.0 / 3, 2.0 / 3, 2.0 / 3);
  EXPECT_NEAR(rotationAngle(r[0], r[1], r[2], r[3]), 0.9, 1e-15);
  EXPECT_NEAR(rotationAngle(-r[0], -r[1], -r[2], -r[3]), 0.9, 1e-15);
  const auto big = turn(2.5, 0, 0, 1);
  EXPECT_NEAR(rotationAngle(big[0], big[1], big[2], big[3]), 2.5, 1e-15);
  EXPECT_NEAR(rotationAngle(1, 1e-10, 0, 0), 2e-10, 1e-24);  // where acos would give 0
  const std::vector<double> u = unwrapAngles({3.0, -3.0, 3.1, -3.1 + 2 * kPi + 2 * kPi});
  EXPECT_NEAR(u[1], -3.0 + 2 * kPi, 1e-15);
  EXPECT_NEAR(u[2], 3.1, 1e-15);
  EXPECT_NEAR(u[3], -3.1 + 2 * kPi, 1e-14);
}

// A helix about z: x = cos t, y = sin t, z = 0.1 t; and the same path flat (z = 0.3 throughout).
TEST(EndEffectorPath3d, HelixInThreeProjections) {
  const auto helix = [](double lift) {
    return makeTrace({"t", "ee_x", "ee_y", "ee_z"}, 50,
                     [lift](std::size_t i, auto&, const auto& at) {
                       const double t = 0.1 * static_cast<double>(i);
                       at("t") = t;
                       at("ee_x") = std::cos(t);
                       at("ee_y") = std::sin(t);
                       at("ee_z") = 0.3 + lift * t;
                     });
  };
  const sim::Trace tr = helix(0.1);
  const graphics::plot::Figure f = runFigure(RunFigure::EndEffectorPath, tr, {});
  ASSERT_EQ(f.panels.size(), 3u);
  const std::vector<std::pair<const char*, const char*>> uv{
      {"ee_x", "ee_y"}, {"ee_x", "ee_z"}, {"ee_y", "ee_z"}};
  for (std::size_t k = 0; k < 3; ++k) {
    const graphics::plot::Panel& p = f.panels[k];
    ASSERT_EQ(p.lines.size(), 1u);
    EXPECT_EQ(p.lines[0].x, tr.column(uv[k].first)) << k;
    EXPECT_EQ(p.lines[0].y, tr.column(uv[k].second)) << k;
    EXPECT_TRUE(p.equal_aspect);
    ASSERT_EQ(p.points.size(), 2u);
    EXPECT_EQ(p.points[1].x, std::vector<double>{tr.column(uv[k].first).back()});
    EXPECT_EQ(p.points[1].y, std::vector<double>{tr.column(uv[k].second).back()});
  }
  EXPECT_NEAR(f.panels[1].lines[0].y.back(), 0.3 + 0.1 * 4.9, 1e-15);
  // Flat at z = 0.3: the one x-y panel of the planar figure.
  EXPECT_EQ(runFigure(RunFigure::EndEffectorPath, helix(0.0), {}).panels.size(), 1u);
}

// A base turning about z at 0.5 rad/s and then tilting about its x: the four panels hold the
// rotation angle and the z-y-x angles of the quaternions; about z only, the yaw figure.
TEST(BaseAttitude3d, RotationAngleAndRollPitchYaw) {
  const auto trace = [](double tilt) {
    return makeTrace({"t", "base_yaw", "base_qw", "base_qx", "base_qy", "base_qz"}, 21,
                     [tilt](std::size_t i, auto&, const auto& at) {
                       const double t = 0.1 * static_cast<double>(i);
                       const auto q = times(turn(0.5 * t, 0, 0, 1), turn(tilt * t, 1, 0, 0));
                       at("t") = t;
                       at("base_yaw") = 0.5 * t;
                       at("base_qw") = q[0];
                       at("base_qx") = q[1];
                       at("base_qy") = q[2];
                       at("base_qz") = q[3];
                     });
  };
  const sim::Trace tr = trace(0.3);
  const graphics::plot::Figure f = runFigure(RunFigure::BaseAttitude, tr, {});
  ASSERT_EQ(f.panels.size(), 4u);
  for (const auto& p : f.panels) ASSERT_EQ(p.lines.size(), 1u);
  for (std::size_t i = 0; i < 21; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    // Rz(a) Rx(b) has w = cos(a/2) cos(b/2): the rotation angle 2 acos of that.
    EXPECT_NEAR(f.panels[0].lines[0].y[i], 2 * std::acos(std::cos(0.25 * t) * std::cos(0.15 * t)),
                1e-7)
        << t;
    EXPECT_NEAR(f.panels[1].lines[0].y[i], 0.3 * t, 1e-14) << t;  // roll
    EXPECT_NEAR(f.panels[2].lines[0].y[i], 0.0, 1e-14) << t;      // pitch
    EXPECT_NEAR(f.panels[3].lines[0].y[i], 0.5 * t, 1e-14) << t;  // yaw
  }
  EXPECT_EQ(runFigure(RunFigure::BaseAttitude, trace(0.0), {}).panels.size(), 1u);
}

}  // namespace spacearm::report
