// The figures of scalar columns over time (Figs. 13, 14, the base attitude): a spec each, and
// the tilting base's own figure.
#include "report/figures/ScalarFigures.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "graphics/plot/Color.h"
#include "graphics/plot/ScaleTicks.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/Attitude.h"
#include "report/figures/FigureParts.h"
#include "report/figures/FigureSlots.h"
#include "report/figures/RunFigureTable.h"
#include "sim/RunMetrics.h"

namespace spacearm::report {

namespace po = graphics::plot::okabe_ito;
using graphics::plot::Figure;
using graphics::plot::Panel;

namespace {

// Spans where x exceeds `above`, merged across gaps under 1/2000 of the run (under half a point
// of a plot).
std::vector<graphics::plot::VSpan> spansAbove(const std::vector<double>& t,
                                              const std::vector<double>& x, double above,
                                              const std::string& name) {
  const double duration = t.empty() ? 0.0 : t.back() - t.front();
  std::vector<double> excess(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) excess[i] = x[i] - above;
  std::vector<graphics::plot::VSpan> out;
  for (const Interval& iv : positiveIntervals(t, excess, duration / 2000.0))
    out.push_back({iv.t0, iv.t1, name});
  return out;
}

struct ScalarPanel {
  std::string title;
  std::string column, legend;  // legend empty: not in the legend
  graphics::plot::Color color;
  AxisText y;
  bool zero_line = false;
  // Non-empty: where the column (a rate) shows `rate_of` rising shaded, under this name.
  std::string positive_spans = {};
  graphics::plot::LegendPlacement legend_at = graphics::plot::LegendPlacement::Auto;
  double height = 200.0;
  // V and V_M fall over many decades, their rates change sign: log and symlog axes.
  graphics::plot::Scale scale = graphics::plot::Scale::Linear;
  // The function the column is the rate of: it rises where the rate exceeds
  // sim::MetricsContext's rise_per_second of its largest value, as the metrics count it
  // (dV_rising_share), so that the rounding of a constant V is not shaded.
  std::string rate_of = {};
};

struct ScalarFigureSpec {
  RunFigure which;
  std::string title;  // before the run suffix
  bool share_x = true;
  std::vector<ScalarPanel> panels;
};

const std::vector<ScalarFigureSpec>& scalarFigureSpecs() {
  using L = graphics::plot::LegendPlacement;
  static const std::vector<ScalarFigureSpec> specs = {
      {RunFigure::Lyapunov,
       "Fig. 13: Lyapunov functions V (Eq. 44) and V_M",
       /*share_x=*/true,
       {{"the paper's V = \u00BD S\u1D40S",
         "V",
         "",
         po::blue,
         {"", "V", "rad\u00B2/s\u00B2"},
         /*zero_line=*/false,
         "",
         L::Auto,
         /*height=*/200.0,
         graphics::plot::Scale::Log},
        {"inertia-weighted V_M = \u00BD s\u1D40M*s, s = K_D\u207B\u00B9S",
         "VM",
         "",
         po::vermillion,
         {"", "V_M", "J"},
         /*zero_line=*/false,
         "",
         L::Auto,
         /*height=*/200.0,
         graphics::plot::Scale::Log}}},
      {RunFigure::LyapunovRate,
       "Fig. 14: rates dV/dt and dV_M/dt, intervals where V and V_M rise shaded",
       /*share_x=*/true,
       {{"the paper's dV/dt",
         "dV",
         "dV/dt",
         po::blue,
         {"", "dV/dt", "rad\u00B2/s\u00B3"},
         /*zero_line=*/true,
         "V rising",
         L::Outside,
         /*height=*/200.0,
         graphics::plot::Scale::SymLog,
         "V"},
        {"inertia-weighted dV_M/dt",
         "dVM",
         "dV_M/dt",
         po::blue,
         {"", "dV_M/dt", "W"},
         /*zero_line=*/true,
         "V_M rising",
         L::Outside,
         /*height=*/200.0,
         graphics::plot::Scale::SymLog,
         "VM"}}},
      {RunFigure::BaseAttitude,
       "Base attitude: yaw of the free-floating base",
       /*share_x=*/false,
       {{"",
         "base_yaw",
         "",
         po::blue,
         {"base yaw", "\u03C8", "rad"},
         /*zero_line=*/true,
         "",
         L::Auto,
         /*height=*/240.0}}},
  };
  return specs;
}

Figure drawScalarFigure(const ScalarFigureSpec& spec, const sim::Trace& trace,
                        const RunInfo& info) {
  requireColumns(spec.which, trace);
  const auto& t = trace.column("t");
  Figure f;
  f.title = spec.title + runSuffix(info);
  f.width = kHalfSlot;
  f.share_x = spec.share_x;
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    const ScalarPanel& s = spec.panels[i];
    const auto& x = trace.column(s.column);
    Panel p;
    p.title = s.title;
    if (!s.positive_spans.empty()) {
      double above = 0;
      if (!s.rate_of.empty() && trace.indexOf(s.rate_of) >= 0) {
        double largest = 0;
        for (double v : trace.column(s.rate_of)) largest = std::max(largest, std::abs(v));
        above = sim::MetricsContext{}.rise_per_second * largest;
      }
      p.spans = spansAbove(t, x, above, s.positive_spans);
    }
    p.lines.push_back({s.legend, t, x, s.color});
    if (s.zero_line) p.hlines.push_back({0.0});
    p.y.label = graphics::plot::axisLabel(s.y.quantity, s.y.symbol, s.y.unit);
    p.y.scale = s.scale;
    if (s.scale == graphics::plot::Scale::SymLog) {
      p.y.linear_width = graphics::plot::symlogLinearWidth(x);
      const int k = static_cast<int>(std::lround(std::log10(*p.y.linear_width)));
      p.title += ", linear in \u00B1" + graphics::plot::decadeLabel(k) + " " + s.y.unit;
    }
    p.legend = s.legend_at;
    p.height = s.height;
    addEventMarkers(p, info, t, i == 0);
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

// A base that tilts: its rotation angle, and its roll, pitch and yaw (z-y-x, Attitude.h), from
// the quaternion columns.
Figure attitudeFigure3d(const sim::Trace& trace, const RunInfo& info) {
  const auto& t = trace.column("t");
  const auto& qw = trace.column("base_qw");
  const auto& qx = trace.column("base_qx");
  const auto& qy = trace.column("base_qy");
  const auto& qz = trace.column("base_qz");
  std::vector<double> angle, roll, pitch, yaw;
  for (std::size_t i = 0; i < t.size(); ++i) {
    angle.push_back(rotationAngle(qw[i], qx[i], qy[i], qz[i]));
    const RollPitchYaw a = rollPitchYaw(qw[i], qx[i], qy[i], qz[i]);
    roll.push_back(a.roll);
    pitch.push_back(a.pitch);
    yaw.push_back(a.yaw);
  }
  roll = unwrapAngles(std::move(roll));
  yaw = unwrapAngles(std::move(yaw));
  Figure f;
  f.title = "Base attitude: rotation angle and z-y-x roll, pitch, yaw" + runSuffix(info);
  f.width = kHalfSlot;
  f.share_x = true;
  struct Series {
    const char* title;
    const std::vector<double>* x;
    const char *quantity, *symbol;
  };
  const Series series[] = {{"rotation angle of the base from the inertial axes, 2 acos|q_w|",
                            &angle, "rotation angle", "\u03B8"},
                           {"roll: about the base's x (last of z-y-x)", &roll, "roll", "\u03C6"},
                           {"pitch: about the base's y", &pitch, "pitch", "\u03D1"},
                           {"yaw: about the inertial z (first of z-y-x)", &yaw, "yaw", "\u03C8"}};
  for (std::size_t i = 0; i < std::size(series); ++i) {
    Panel p;
    p.title = series[i].title;
    p.lines.push_back({"", t, *series[i].x, po::blue});
    p.hlines.push_back({0.0});
    p.y.label = graphics::plot::axisLabel(series[i].quantity, series[i].symbol, "rad");
    p.height = 170;
    addEventMarkers(p, info, t, i == 0);
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

}  // namespace

Figure scalarTimeFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (which == RunFigure::BaseAttitude && missingColumns(which, trace).empty() && baseTilts(trace))
    return attitudeFigure3d(trace, info);
  for (const ScalarFigureSpec& spec : scalarFigureSpecs())
    if (spec.which == which) return drawScalarFigure(spec, trace, info);
  throw std::invalid_argument("not a figure of scalar columns: " + runFigureRow(which).label);
}

bool baseTilts(const sim::Trace& trace) {
  for (const char* c : {"base_qw", "base_qx", "base_qy", "base_qz"})
    if (trace.indexOf(c) < 0) return false;
  for (const char* c : {"base_qx", "base_qy"}) {
    const auto& v = trace.column(c);
    if (std::any_of(v.begin(), v.end(), [](double x) { return !(std::abs(x) <= kOutOfPlane); }))
      return true;
  }
  return false;
}

std::vector<Interval> positiveIntervals(const std::vector<double>& t, const std::vector<double>& x,
                                        double min_gap) {
  if (t.size() != x.size())
    throw std::invalid_argument("positiveIntervals: t has " + std::to_string(t.size()) +
                                " samples, x " + std::to_string(x.size()));
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] >= t[i - 1]))
      throw std::invalid_argument("positiveIntervals: t decreases at sample " + std::to_string(i));
  const auto positive = [&](std::size_t i) { return x[i] > 0.0; };  // NaN: false
  // Where the line through samples a (not positive) and b (positive) crosses zero.
  const auto crossing = [&](std::size_t a, std::size_t b) {
    if (!std::isfinite(x[a]) || !std::isfinite(x[b])) return t[b];
    return t[a] + (t[b] - t[a]) * (0.0 - x[a]) / (x[b] - x[a]);
  };
  std::vector<Interval> out;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!positive(i)) continue;
    std::size_t j = i;
    while (j + 1 < n && positive(j + 1)) ++j;
    const double t0 = i == 0 ? t[0] : crossing(i - 1, i);
    const double t1 = j + 1 == n ? t[j] : crossing(j + 1, j);
    if (!out.empty() && t0 - out.back().t1 <= min_gap)
      out.back().t1 = t1;
    else
      out.push_back({t0, t1});
    i = j;
  }
  return out;
}

}  // namespace spacearm::report
