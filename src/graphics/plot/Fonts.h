// The figures' fonts: DejaVu Sans regular and bold, unhinted, and the type of a text role in them.
#pragma once

#include <cairo.h>

#include "graphics/plot/Color.h"
#include "graphics/raster/Font.h"
#include "graphics/raster/Text.h"

namespace spacearm::graphics::plot {

// The type of a role of text in a figure (title, axis label, tick label: plot/Style.h).
struct TextStyle {
  double size = 10.0;  // pt
  bool bold = false;
  Color color = ink::text;
};

// Unhinted (raster::Hinting::None), so that glyph advances are linear in the size and the same
// on the PNG, SVG and PDF surfaces. The font options are set on every context, so neither the
// system's font configuration nor its defaults change a figure.
class Fonts {
 public:
  Fonts() = default;
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  const cairo_font_options_t* options() const { return regular_.options(); }

  // The role's type for the text code (raster/Text.h).
  raster::TextStyle at(const TextStyle& role) const {
    const Color& c = role.color;
    return {role.bold ? &bold_ : &regular_, role.size, {c.r, c.g, c.b, c.a}};
  }

 private:
  raster::Font regular_{raster::Hinting::None};
  raster::Font bold_{raster::Hinting::None, true};
};

}  // namespace spacearm::graphics::plot
