// The figures' two faces and the font options every figure is drawn with.
#include "graphics/plot/Fonts.h"

#include <cairo-ft.h>

#include "graphics/raster/FontFace.h"

namespace spacearm::graphics::plot {

Fonts::Fonts() {
  regular_ = raster::fontFace(raster::bundledFont(false), FT_LOAD_NO_HINTING, "DejaVuSans.ttf");
  try {
    bold_ = raster::fontFace(raster::bundledFont(true), FT_LOAD_NO_HINTING, "DejaVuSans-Bold.ttf");
  } catch (...) {
    cairo_font_face_destroy(regular_);
    throw;
  }
  options_ = cairo_font_options_create();
  cairo_font_options_set_antialias(options_, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options_, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options_, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_subpixel_order(options_, CAIRO_SUBPIXEL_ORDER_RGB);
}

Fonts::~Fonts() {
  cairo_font_options_destroy(options_);
  cairo_font_face_destroy(bold_);
  cairo_font_face_destroy(regular_);
}

}  // namespace spacearm::graphics::plot
