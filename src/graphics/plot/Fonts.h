// The bundled fonts, loaded through FreeType with explicit rendering options (no fontconfig).
#pragma once

#include <cairo.h>

#include "graphics/raster/Text.h"

namespace spacearm::graphics::plot {

// DejaVu Sans regular and bold as embedded in the program, through FreeType alone
// (raster/FontFace.h: no fontconfig, no FREETYPE_PROPERTIES from the environment), unhinted.
// The font options below are set on every context, so neither the system's font configuration
// nor its defaults change a figure.
class Fonts {
 public:
  Fonts();
  ~Fonts();
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  cairo_font_face_t* face(bool bold) const { return bold ? bold_ : regular_; }

  // Grey antialiasing, no hinting, no hinted metrics: glyph advances are then linear in the
  // size, the same on the PNG, SVG and PDF surfaces and at any device scale.
  const cairo_font_options_t* options() const { return options_; }

  // The face at a size with these options, for the text layer (raster/Text.h).
  raster::FontSpec at(double size, bool bold) const { return {face(bold), options_, size}; }

 private:
  cairo_font_face_t* regular_ = nullptr;
  cairo_font_face_t* bold_ = nullptr;
  cairo_font_options_t* options_ = nullptr;
};

}  // namespace spacearm::graphics::plot
