// Points, rectangles and the linear data-to-page maps of the axes.
#pragma once

#include <algorithm>

namespace spacearm::plot {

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

// v in data units -> p on the page: d0 -> p0, d1 -> p1 (p1 < p0 for a y axis).
struct LinearMap {
  double d0 = 0.0, d1 = 1.0, p0 = 0.0, p1 = 1.0;
  double operator()(double v) const { return p0 + (v - d0) * (p1 - p0) / (d1 - d0); }
  double inverse(double p) const { return d0 + (p - p0) * (d1 - d0) / (p1 - p0); }
};

}  // namespace spacearm::plot
