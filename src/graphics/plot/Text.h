// Measuring and drawing one line of text with the bundled fonts, anchored and rotated: the
// figures' front end of raster/Text.h (sizes in pt, styles, invalid UTF-8 made safe).
#pragma once

#include <cairo.h>

#include <string_view>

#include "graphics/plot/Color.h"
#include "graphics/plot/Fonts.h"
#include "graphics/raster/Text.h"

namespace spacearm::graphics::plot {

struct TextStyle {
  double size = 10.0;  // pt
  bool bold = false;
  Color color = ink::text;
};

using raster::HAlign;
using raster::VAlign;

// Text on one cairo context. Sizes are of the font design (ascent, descent), not of the ink,
// so that labels of different digits line up.
class Text {
 public:
  Text(cairo_t* cr, const Fonts& fonts) : cr_(cr), fonts_(fonts) {}

  double width(std::string_view s, const TextStyle& style) const;
  double ascent(const TextStyle& style) const;
  double descent(const TextStyle& style) const;
  double height(const TextStyle& style) const { return ascent(style) + descent(style); }

  // Draws s with its anchor (h, v) at (x, y), turned by angle (radians, counter-clockwise on
  // the page: pi/2 reads bottom to top).
  void draw(std::string_view s, double x, double y, const TextStyle& style, HAlign h, VAlign v,
            double angle = 0.0) const;

 private:
  cairo_t* cr_;
  const Fonts& fonts_;
};

// A context for measuring only (a 1x1 image surface): the layout uses it before any surface
// of the right size exists. Measures agree with every surface (hinted metrics are off).
class Measurer {
 public:
  explicit Measurer(const Fonts& fonts) : text_(context_.get(), fonts) {}
  const Text& text() const { return text_; }

 private:
  raster::MeasuringContext context_;
  Text text_;
};

}  // namespace spacearm::graphics::plot
