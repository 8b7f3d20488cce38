// What a panel's legend lists, and the points of its data a legend box must not hide.
#pragma once

#include <vector>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Geometry.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Legend.h"

namespace spacearm::graphics::plot {

// The named lines, points, bands, spans (each name once) and bar series, in that order.
std::vector<LegendEntry> legendEntries(const Panel& p, const PanelLayout& pl);

// What the data covers on the page: the samples a legend box is checked against.
std::vector<Point> occupiedSamples(const Panel& p, const PanelLayout& pl);

}  // namespace spacearm::graphics::plot
