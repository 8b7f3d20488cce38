// Where a bar of a grouped bar chart stands on the page.
#pragma once

#include <cmath>
#include <cstddef>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Geometry.h"

namespace spacearm::graphics::plot {

// Bar `series` of `series_count` in category `category` with height `value`: the group takes
// style::kBarGroup of the category's unit width around x = category, split evenly among the
// series, and each bar is inset by min(0.6 pt, a tenth of its slot) on either side so that
// neighbours stay apart. The rectangle spans from y = 0 (on a log axis: the axis's lower end)
// to y = value (either way up).
Rect barRect(const AxisMap& x, const AxisMap& y, std::size_t category, std::size_t series,
             std::size_t series_count, double value);

// f(rect, series) for every bar of the chart with a value the axis can place (none where it is
// not finite, or not positive on a log axis), category by category.
template <class F>
void forEachBar(const BarChart& b, const AxisMap& x, const AxisMap& y, F&& f) {
  for (std::size_t c = 0; c < b.categories.size(); ++c)
    for (std::size_t s = 0; s < b.series.size(); ++s) {
      const double v = b.series[s].values[c];
      if (std::isfinite(v) && std::isfinite(y(v))) f(barRect(x, y, c, s, b.series.size(), v), s);
    }
}

}  // namespace spacearm::graphics::plot
