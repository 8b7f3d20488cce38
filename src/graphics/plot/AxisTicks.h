// The ticks of an axis that fit its length without their labels touching.
#pragma once

#include <string>
#include <vector>

#include "graphics/plot/Layout.h"
#include "graphics/raster/Text.h"

namespace spacearm::graphics::plot {

// The best ticks inside [lo, hi] over `length` pt: about one per 85 pt across or 42 pt up,
// fewer while labels (in ts) would touch (the legibility part of Talbot et al., done by search).
// Log and symlog axes label every stride-th decade, for the first stride that fits.
AxisLayout axisTicks(double lo, double hi, double length, bool vertical, const raster::Text& text,
                     const raster::TextStyle& ts, const AxisScale& scale = {});

// The x axis of a bar panel: a tick and a label at each category.
AxisLayout categoryAxis(double lo, double hi, const std::vector<std::string>& labels);

// The widest of the labels in ts.
double maxWidth(const std::vector<std::string>& labels, const raster::Text& text,
                const raster::TextStyle& ts);

}  // namespace spacearm::graphics::plot
