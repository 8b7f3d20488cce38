// Bar geometry, shared by the drawing and by the legend's view of what the data covers.
#include "graphics/plot/Bars.h"

#include <algorithm>
#include <cmath>

#include "graphics/plot/Style.h"

namespace spacearm::graphics::plot {

Rect barRect(const AxisMap& x, const AxisMap& y, std::size_t category, std::size_t series,
             std::size_t series_count, double value) {
  const double bw = style::kBarGroup / static_cast<double>(std::max<std::size_t>(1, series_count));
  const double left =
      static_cast<double>(category) - style::kBarGroup / 2 + static_cast<double>(series) * bw;
  double x0 = x(left), x1 = x(left + bw);
  const double gap = std::min(style::kBarMaxGap, (x1 - x0) * style::kBarGapFraction);
  x0 += gap, x1 -= gap;
  // On a log axis a bar stands on the axis's lower end, which is where its zero would be.
  const double base = y.scale.kind == Scale::Log ? std::min(y.d0, y.d1) : 0.0;
  const double y0 = y(base), y1 = y(value);
  return {x0, std::min(y0, y1), x1 - x0, std::abs(y1 - y0)};
}

}  // namespace spacearm::graphics::plot
