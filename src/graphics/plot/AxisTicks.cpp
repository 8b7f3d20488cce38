// Tick searches for linear, log and symlog axes, measured against their labels' widths.
#include "graphics/plot/AxisTicks.h"

#include <algorithm>
#include <cmath>

#include "graphics/plot/ScaleTicks.h"

namespace spacearm::graphics::plot {

namespace {

// Ticks of a log or symlog axis, every stride-th decade labelled for the first stride (1, 2, 3,
// 5, 10, ...) whose labels do not touch.
AxisLayout scaleAxisTicks(double lo, double hi, const AxisScale& scale, double length,
                          bool vertical, const raster::Text& text, const raster::TextStyle& ts) {
  const AxisMap map{lo, hi, 0.0, length, scale};
  AxisLayout out{lo, hi, {}, {}, scale, {}};
  static const int strides[] = {1, 2, 3, 5, 10, 20, 50, 100};
  for (int stride : strides) {
    ScaleTicks t = scale.kind == Scale::Log ? logTicks(lo, hi, stride)
                                            : symlogTicks(lo, hi, scale.linear_width, stride);
    bool fits = true;
    for (std::size_t i = 1; i < t.major.values.size() && fits; ++i) {
      const double gap = std::abs(map(t.major.values[i]) - map(t.major.values[i - 1]));
      const double need =
          vertical ? text.height(ts) + 2.0
                   : (text.width(t.labels.labels[i - 1], ts) + text.width(t.labels.labels[i], ts)) /
                             2.0 +
                         8.0;
      fits = gap >= need;
    }
    out.ticks = std::move(t.major);
    out.labels = std::move(t.labels);
    out.minor = std::move(t.minor);
    if (fits) break;
  }
  return out;
}

}  // namespace

AxisLayout axisTicks(double lo, double hi, double length, bool vertical, const raster::Text& text,
                     const raster::TextStyle& ts, const AxisScale& scale) {
  if (scale.kind != Scale::Linear) return scaleAxisTicks(lo, hi, scale, length, vertical, text, ts);
  const int m0 = std::clamp(static_cast<int>(std::lround(length / (vertical ? 42.0 : 85.0))), 3,
                            vertical ? 9 : 10);
  AxisLayout out{lo, hi, {}, {}, scale, {}};
  for (int m = m0; m >= 2; --m) {
    TickOptions inside;
    inside.only_inside = true;
    TickSet t = extendedTicks(lo, hi, m, inside).within(lo, hi);
    for (int extra = 1; t.values.size() < 2 && extra <= 6; ++extra)
      t = extendedTicks(lo, hi, m + extra, inside).within(lo, hi);
    TickLabels l = labelTicks(t);
    bool fits = true;
    const double per = length / (hi - lo);
    for (std::size_t i = 1; i < t.values.size() && fits; ++i) {
      const double gap = (t.values[i] - t.values[i - 1]) * per;
      const double need =
          vertical ? text.height(ts) + 2.0
                   : (text.width(l.labels[i - 1], ts) + text.width(l.labels[i], ts)) / 2.0 + 8.0;
      fits = gap >= need;
    }
    out.ticks = std::move(t);
    out.labels = std::move(l);
    if (fits) break;
  }
  return out;
}

AxisLayout categoryAxis(double lo, double hi, const std::vector<std::string>& labels) {
  AxisLayout a{lo, hi, {}, {}, {}, {}};
  for (std::size_t c = 0; c < labels.size(); ++c) a.ticks.values.push_back(static_cast<double>(c));
  a.ticks.exact = false;
  a.labels.labels = labels;
  return a;
}

double maxWidth(const std::vector<std::string>& labels, const raster::Text& text,
                const raster::TextStyle& ts) {
  double w = 0.0;
  for (const auto& s : labels) w = std::max(w, text.width(s, ts));
  return w;
}

}  // namespace spacearm::graphics::plot
