// The ranges a panel's data covers along x, y and the colour scale, in an axis scale's terms.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "graphics/plot/Figure.h"
#include "graphics/plot/ScaleTicks.h"

namespace spacearm::graphics::plot {

// Throws std::invalid_argument("figure: " + what) unless ok.
void checkFigure(bool ok, const std::string& what);

// The span of the finite values added; empty until one is.
struct DataRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const DataRange& r) {
    if (r.empty()) return;
    add(r.lo);
    add(r.hi);
  }
  bool empty() const { return !(lo <= hi); }
};

// Calls f(v[i]) where partner[i] is finite: a point the line breaks at does not count.
template <class F>
void eachPaired(const std::vector<double>& v, const std::vector<double>& partner, F&& f) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::isfinite(partner[i])) f(v[i]);
}

// The x values that the automatic x range covers, in data units.
template <class F>
void eachX(const Panel& p, F&& f) {
  if (p.bars) {
    f(-0.5);
    f(static_cast<double>(p.bars->categories.size()) - 0.5);
    return;
  }
  if (p.heatmap) {
    f(p.heatmap->x0);
    f(p.heatmap->x1);
    return;
  }
  bool any = false;
  const auto g = [&](double v) {
    any = any || std::isfinite(v);
    f(v);
  };
  for (const auto& s : p.lines) eachPaired(s.x, s.y, g);
  for (const auto& s : p.points) eachPaired(s.x, s.y, g);
  for (const auto& m : p.markers) g(m.x);
  if (!any)
    for (const auto& s : p.spans) f(s.x0), f(s.x1);
}

// The y values that the automatic y range covers, in data units.
template <class F>
void eachY(const Panel& p, F&& f) {
  if (p.heatmap) {
    f(p.heatmap->y0);
    f(p.heatmap->y1);
    return;
  }
  if (p.bars) {
    f(0.0);
    for (const auto& s : p.bars->series)
      for (double v : s.values) f(v);
  }
  for (const auto& s : p.lines) eachPaired(s.y, s.x, f);
  for (const auto& s : p.points) eachPaired(s.y, s.x, f);
  for (const auto& b : p.bands) f(b.y0), f(b.y1);
  for (const auto& h : p.hlines) f(h.y);
}

// The scale of an axis over the values `each` visits: a symlog axis's linear width as given or
// from the values (Figure.h).
template <class Each>
AxisScale scaleOf(const Axis& axis, Each&& each) {
  AxisScale s{axis.scale, 1.0};
  if (axis.scale != Scale::SymLog) return s;
  if (axis.linear_width) {
    s.linear_width = *axis.linear_width;
    return s;
  }
  std::vector<double> values;
  each([&](double v) { values.push_back(v); });
  s.linear_width = symlogLinearWidth(values);
  return s;
}

// The range of the values `each` visits, in the scale's terms (forward(v)).
template <class Each>
DataRange scaledRange(const AxisScale& scale, Each&& each) {
  DataRange r;
  each([&](double v) { r.add(scale.forward(v)); });
  return r;
}

// The axis range in data units: explicit limits as given, automatic ones from the data (r, in
// the scale's terms) with a margin in the scale's terms.
std::pair<double, double> resolveRange(DataRange r, const Axis& axis, const AxisScale& scale,
                                       double margin_lo, double margin_hi);

// The colour range of a heat map: as given, else the finite min and max.
std::pair<double, double> colorRange(const HeatMap& h);

}  // namespace spacearm::graphics::plot
