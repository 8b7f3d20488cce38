// Where a bar of a grouped bar chart stands on the page.
#pragma once

#include <cstddef>

#include "report/plot/Geometry.h"

namespace spacearm::plot {

// Bar `series` of `series_count` in category `category` with height `value`: the group takes
// style::kBarGroup of the category's unit width around x = category, split evenly among the
// series, and each bar is inset by min(0.6 pt, a tenth of its slot) on either side so that
// neighbours stay apart. The rectangle spans from y = 0 to y = value (either way up).
Rect barRect(const LinearMap& x, const LinearMap& y, std::size_t category, std::size_t series,
             std::size_t series_count, double value);

}  // namespace spacearm::plot
