// Drawing a laid-out figure on any cairo context (image, SVG and PDF share this code).
#pragma once

#include <cairo.h>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Fonts.h"
#include "graphics/plot/Layout.h"

namespace spacearm::graphics::plot {

// Draws fig as laid out in layout, in pt (the caller scales the context for the device).
void drawFigure(cairo_t* cr, const Figure& fig, const FigureLayout& layout, const Fonts& fonts);

}  // namespace spacearm::graphics::plot
