// Paper-like sample signals: pulse tracking, sliding surfaces, Lyapunov rate, fuzzy map, bars.
#include "SampleFigures.h"

#include <cmath>

#include "graphics/plot/TextFormat.h"

namespace spacearm::graphics::plot::samples {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> timeGrid(double t1, int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = t1 * i / (n - 1);
  return t;
}

// A smoothed pulse from t0 to t1 of height a.
double pulse(double t, double t0, double t1, double a) {
  const auto s = [](double x) { return 0.5 * (1 + std::tanh(x)); };
  return a * (s(4 * (t - t0)) - s(4 * (t - t1)));
}

// The response of a second-order tracker with a disturbance at 20 s.
std::vector<double> track(const std::vector<double>& t, const std::vector<double>& r, double wn,
                          double zeta, double dist) {
  std::vector<double> y(t.size());
  double x = 0, v = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    y[i] = x;
    if (i + 1 == t.size()) break;
    const double dt = t[i + 1] - t[i];
    const double d = t[i] >= 20.0 && t[i] < 20.5 ? dist : 0.0;
    const double a = wn * wn * (r[i] - x) - 2 * zeta * wn * v + d;
    v += a * dt;
    x += v * dt;
  }
  return y;
}

}  // namespace

Figure trajectory() {
  const auto t = timeGrid(30.0, 3001);
  Figure f;
  f.title = "Desired and actual joint angles (pulse reference)";
  f.share_x = true;
  for (int j : {2, 3}) {
    std::vector<double> r(t.size());
    const double a = j == 2 ? 0.8 : -0.5;
    for (std::size_t i = 0; i < t.size(); ++i) r[i] = pulse(t[i], 5.0, 15.0, a);
    Panel p;
    p.title = "joint " + std::to_string(j);
    p.y.label = axisLabel("", "q" + subscript(j), "rad");
    p.lines.push_back({"desired", t, r, okabe_ito::black, Dash::Dashed, 1.2});
    p.lines.push_back({"actual", t, track(t, r, j == 2 ? 2.2 : 1.6, 0.7, j == 2 ? 6.0 : -4.0),
                       std::nullopt, Dash::Solid, 1.6});
    p.markers.push_back({5.0, "reference rises"});
    p.markers.push_back({15.0, "reference falls"});
    p.markers.push_back({20.0, "disturbance", okabe_ito::vermillion, Dash::Dashed});
    p.height = 200;
    f.panels.push_back(std::move(p));
  }
  f.panels.back().x.label = axisLabel("time", "t", "s");
  return f;
}

Figure slidingSurface() {
  const auto t = timeGrid(10.0, 2001);
  Figure f;
  f.title = "Sliding surfaces with the boundary layer";
  Panel p;
  const double delta = 0.05;
  std::vector<double> s2(t.size()), s3(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    s2[i] = 0.6 * std::exp(-1.5 * t[i]) * std::cos(3 * t[i]) + 0.02 * std::sin(40 * t[i]);
    s3[i] = -0.35 * std::exp(-1.1 * t[i]) + 0.015 * std::sin(33 * t[i] + 1);
  }
  p.bands.push_back({-delta, delta, "boundary layer \u00B1\u03B4"});
  p.lines.push_back({"S" + subscript(2), t, s2});
  p.lines.push_back({"S" + subscript(3), t, s3});
  p.hlines.push_back({0.0, ""});
  p.x.label = axisLabel("time", "t", "s");
  p.y.label = axisLabel("sliding surface", "S", "rad/s");
  p.height = 260;
  f.panels.push_back(std::move(p));
  return f;
}

Figure lyapunovRate() {
  const auto t = timeGrid(10.0, 2001);
  Figure f;
  f.title = "Rate of the Lyapunov function";
  Panel p;
  std::vector<double> dv(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    dv[i] = -2.0 * std::exp(-0.8 * t[i]) + 0.35 * std::exp(-0.3 * t[i]) * std::sin(2.5 * t[i]);
  // Intervals where dV/dt > 0.
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (dv[i] <= 0) continue;
    std::size_t j = i;
    while (j + 1 < t.size() && dv[j + 1] > 0) ++j;
    p.spans.push_back({t[i], t[j], "dV/dt > 0"});
    i = j;
  }
  p.lines.push_back({"dV/dt", t, dv, okabe_ito::blue});
  p.hlines.push_back({0.0, ""});
  p.x.label = axisLabel("time", "t", "s");
  p.y.label = axisLabel("", "dV/dt", "J/s");
  p.height = 240;
  f.panels.push_back(std::move(p));
  return f;
}

Figure fuzzySurface() {
  Figure f;
  f.title = "Fuzzy gain K\u2032p over (e, \u0117)";
  Panel p;
  HeatMap h;
  h.nx = 121;
  h.ny = 101;
  h.x0 = -1.0, h.x1 = 1.0, h.y0 = -2.0, h.y1 = 2.0;
  for (std::size_t iy = 0; iy < h.ny; ++iy)
    for (std::size_t ix = 0; ix < h.nx; ++ix) {
      const double e = h.x0 + (ix + 0.5) * (h.x1 - h.x0) / h.nx;
      const double de = h.y0 + (iy + 0.5) * (h.y1 - h.y0) / h.ny;
      h.values.push_back(0.5 + 0.45 * std::tanh(2.5 * std::abs(e)) * std::cos(0.6 * de) -
                         0.1 * std::tanh(de));
    }
  h.colorbar_label = "K\u2032p";
  for (double v : {-1.0, -0.5, 0.0, 0.5, 1.0}) h.grid_x.push_back(v);
  for (double v : {-2.0, -1.0, 0.0, 1.0, 2.0}) h.grid_y.push_back(v);
  p.heatmap = h;
  // A phase path spiralling in to the origin.
  std::vector<double> e, de;
  for (int i = 0; i <= 600; ++i) {
    const double s = i * 0.02;
    e.push_back(0.85 * std::exp(-0.35 * s) * std::cos(2 * s));
    de.push_back(-1.7 * std::exp(-0.35 * s) * std::sin(2 * s));
  }
  p.lines.push_back({"phase path (e, \u0117)", e, de, okabe_ito::vermillion, Dash::Solid, 1.6});
  p.points.push_back(
      {"start", {e.front()}, {de.front()}, Color::hex(0xFFFFFF), MarkerShape::Circle, 7});
  p.x.label = axisLabel("error", "e", "rad");
  p.y.label = axisLabel("error rate", "\u0117", "rad/s");
  p.height = 340;
  f.width = 560;
  f.panels.push_back(std::move(p));
  return f;
}

Figure comparison() {
  Figure f;
  f.title = "RMS tracking error by case and controller";
  Panel p;
  BarChart b;
  b.categories = {"step", "pulse", "sine", "disturbance", "parameter error"};
  b.series.push_back({"fuzzy SMC-PID", {0.012, 0.018, 0.009, 0.021, 0.016}});
  b.series.push_back({"SMC-PID", {0.015, 0.024, 0.011, 0.034, 0.027}});
  b.series.push_back({"PID", {0.031, 0.046, 0.022, 0.081, 0.052}});
  p.bars = b;
  p.y.label = axisLabel("RMS error", "e\u0305", "rad");
  p.height = 260;
  f.panels.push_back(std::move(p));
  return f;
}

Figure endEffectorPath() {
  Figure f;
  f.title = "End-effector path in the plane";
  Panel p;
  std::vector<double> x, y, xd, yd;
  for (int i = 0; i <= 400; ++i) {
    const double s = i / 400.0;
    xd.push_back(1.2 + 0.3 * std::cos(2 * kPi * s));
    yd.push_back(0.8 + 0.3 * std::sin(2 * kPi * s));
    x.push_back(xd.back() + 0.02 * std::sin(9 * kPi * s) * (1 - s));
    y.push_back(yd.back() + 0.025 * std::cos(7 * kPi * s) * (1 - s));
  }
  p.lines.push_back({"desired", xd, yd, okabe_ito::black, Dash::Dashed, 1.2});
  p.lines.push_back({"actual", x, y});
  p.points.push_back({"samples every 5 s",
                      {x[0], x[100], x[200], x[300]},
                      {y[0], y[100], y[200], y[300]},
                      okabe_ito::orange,
                      MarkerShape::Diamond,
                      7});
  p.x.label = axisLabel("", "x", "m");
  p.y.label = axisLabel("", "y", "m");
  p.equal_aspect = true;
  p.height = 320;
  f.width = 480;
  f.panels.push_back(std::move(p));
  return f;
}

Figure smallValues() {
  const auto t = timeGrid(10.0, 1001);
  Figure f;
  f.title = "Lyapunov function";
  Panel p;
  std::vector<double> v(t.size()), vm(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    v[i] = 4.2e-4 * std::exp(-0.6 * t[i]);
    vm[i] = 3.1e-4 * std::exp(-0.45 * t[i]);
  }
  p.lines.push_back({"V", t, v});
  p.lines.push_back({"V" + std::string("\u2098"), t, vm, std::nullopt, Dash::DashDot});
  p.x.label = axisLabel("time", "t", "s");
  p.y.label = axisLabel("", "V", "J");
  f.panels.push_back(std::move(p));
  return f;
}

std::vector<std::pair<std::string, Figure>> all() {
  return {{"trajectory", trajectory()},      {"sliding_surface", slidingSurface()},
          {"lyapunov_rate", lyapunovRate()}, {"fuzzy_surface", fuzzySurface()},
          {"comparison", comparison()},      {"end_effector_path", endEffectorPath()},
          {"small_values", smallValues()}};
}

}  // namespace spacearm::graphics::plot::samples
