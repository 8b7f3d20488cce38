// Legend placement: count the data samples under each candidate box, take the emptiest.
#include "graphics/plot/Legend.h"

#include <cmath>

namespace spacearm::graphics::plot {

Rect legendCornerBox(const Rect& plot, double w, double h, LegendPlacement corner, double inset) {
  const double left = plot.x + inset;
  const double right = plot.right() - inset - w;
  const double top = plot.y + inset;
  const double bottom = plot.bottom() - inset - h;
  switch (corner) {
    case LegendPlacement::UpperLeft:
      return {left, top, w, h};
    case LegendPlacement::LowerRight:
      return {right, bottom, w, h};
    case LegendPlacement::LowerLeft:
      return {left, bottom, w, h};
    case LegendPlacement::UpperRight:
    default:
      return {right, top, w, h};
  }
}

LegendChoice chooseLegendPlace(const Rect& plot, double w, double h,
                               const std::vector<Point>& samples, LegendPlacement wanted,
                               double inset, double outside_x) {
  LegendChoice out;
  if (wanted == LegendPlacement::Hidden) return out;
  const auto count = [&](const Rect& box) {
    const Rect b = box.inflated(2.0);
    std::size_t n = 0;
    for (const auto& p : samples) n += b.contains(p) ? 1 : 0;
    return n;
  };
  const Rect outside{outside_x, plot.y, w, h};
  if (wanted == LegendPlacement::Outside) {
    out.placement = wanted;
    out.box = outside;
    return out;
  }
  if (wanted != LegendPlacement::Auto) {
    out.placement = wanted;
    out.box = legendCornerBox(plot, w, h, wanted, inset);
    out.covered = count(out.box);
    return out;
  }
  const bool fits = w + 2 * inset <= plot.w && h + 2 * inset <= plot.h;
  if (fits) {
    for (auto corner : {LegendPlacement::UpperRight, LegendPlacement::UpperLeft,
                        LegendPlacement::LowerRight, LegendPlacement::LowerLeft}) {
      const Rect box = legendCornerBox(plot, w, h, corner, inset);
      if (count(box) == 0) {
        out.placement = corner;
        out.box = box;
        return out;
      }
    }
  }
  out.placement = LegendPlacement::Outside;
  out.box = outside;
  return out;
}

void samplePolyline(const std::vector<Point>& pts, double step, const Rect& clip,
                    std::vector<Point>& out) {
  const auto ok = [](const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  const auto keep = [&](const Point& p) {
    if (clip.contains(p)) out.push_back(p);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!ok(pts[i])) continue;
    keep(pts[i]);
    if (i + 1 >= pts.size() || !ok(pts[i + 1])) continue;
    const double dx = pts[i + 1].x - pts[i].x, dy = pts[i + 1].y - pts[i].y;
    const double len = std::hypot(dx, dy);
    const int n = static_cast<int>(std::min(1e6, std::floor(len / step)));
    for (int k = 1; k < n; ++k) {
      const double t = k * step / len;
      keep({pts[i].x + t * dx, pts[i].y + t * dy});
    }
  }
}

}  // namespace spacearm::graphics::plot
