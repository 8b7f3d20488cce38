// Points, rectangles, axis scales (linear, log10, symmetric log) and the data-to-page maps.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace spacearm::graphics::plot {

struct Point {
  double x = 0.0, y = 0.0;
};

// Page coordinates in pt, y down.
struct Rect {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
  bool contains(Point p) const { return p.x >= x && p.x <= right() && p.y >= y && p.y <= bottom(); }
  bool intersects(const Rect& o) const {
    return x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom();
  }
  Rect inflated(double d) const { return {x - d, y - d, w + 2 * d, h + 2 * d}; }
};

enum class Scale { Linear, Log, SymLog };

// The transform an axis is linear in. Log: log10 v, and none (NaN) for v <= 0, so that such a
// point is not drawn and breaks a line as a non-finite value does. SymLog (matplotlib's symlog
// with linscale 1): v / c for |v| <= c, sign(v) (1 + log10(|v| / c)) beyond, c = linear_width > 0:
// linear about zero, a decade of the page per decade of |v| outside.
struct AxisScale {
  Scale kind = Scale::Linear;
  double linear_width = 1.0;  // SymLog's c

  double forward(double v) const {
    switch (kind) {
      case Scale::Linear:
        return v;
      case Scale::Log:
        return v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
      case Scale::SymLog: {
        const double a = std::abs(v);
        if (!(a > linear_width)) return v / linear_width;  // also NaN
        return std::copysign(1.0 + std::log10(a / linear_width), v);
      }
    }
    return v;
  }
  double inverse(double u) const {
    switch (kind) {
      case Scale::Linear:
        return u;
      case Scale::Log:
        return std::pow(10.0, u);
      case Scale::SymLog:
        if (std::abs(u) <= 1.0) return u * linear_width;
        return std::copysign(linear_width * std::pow(10.0, std::abs(u) - 1.0), u);
    }
    return u;
  }
};

// v in data units -> p on the page: d0 -> p0, d1 -> p1 (p1 < p0 for a y axis), linear in
// scale.forward(v). A v the scale has no place for (v <= 0 on a log axis) maps to NaN.
struct AxisMap {
  double d0 = 0.0, d1 = 1.0, p0 = 0.0, p1 = 1.0;
  AxisScale scale = {};

  double operator()(double v) const {
    if (scale.kind == Scale::Linear) return p0 + (v - d0) * (p1 - p0) / (d1 - d0);
    const double u0 = scale.forward(d0), u1 = scale.forward(d1);
    return p0 + (scale.forward(v) - u0) * (p1 - p0) / (u1 - u0);
  }
  double inverse(double p) const {
    if (scale.kind == Scale::Linear) return d0 + (p - p0) * (d1 - d0) / (p1 - p0);
    const double u0 = scale.forward(d0), u1 = scale.forward(d1);
    return scale.inverse(u0 + (p - p0) * (u1 - u0) / (p1 - p0));
  }
};

}  // namespace spacearm::graphics::plot
