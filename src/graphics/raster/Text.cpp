// Text extents and anchored drawing through cairo's text API on the FreeType faces.
#include "graphics/raster/Text.h"

namespace spacearm::graphics::raster {

void selectFont(cairo_t* cr, const FontSpec& font) {
  cairo_set_font_face(cr, font.face);
  cairo_set_font_size(cr, font.size);
  cairo_set_font_options(cr, font.options);
}

double textAdvance(cairo_t* cr, const FontSpec& font, const std::string& utf8) {
  cairo_save(cr);
  selectFont(cr, font);
  cairo_text_extents_t e;
  cairo_text_extents(cr, utf8.c_str(), &e);
  cairo_restore(cr);
  return e.x_advance;
}

FontExtents fontExtents(cairo_t* cr, const FontSpec& font) {
  cairo_save(cr);
  selectFont(cr, font);
  cairo_font_extents_t e;
  cairo_font_extents(cr, &e);
  cairo_restore(cr);
  return {e.ascent, e.descent};
}

void drawText(cairo_t* cr, const FontSpec& font, const std::string& utf8, double x, double y,
              HAlign h, VAlign v, double angle, const UnitRgba& color) {
  cairo_save(cr);
  selectFont(cr, font);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_text_extents_t te;
  cairo_text_extents(cr, utf8.c_str(), &te);
  double dx = 0.0;
  if (h == HAlign::Center) dx = -te.x_advance / 2.0;
  if (h == HAlign::Right) dx = -te.x_advance;
  double dy = 0.0;  // from the anchor down to the baseline
  switch (v) {
    case VAlign::Top:
      dy = fe.ascent;
      break;
    case VAlign::Middle:
      dy = (fe.ascent - fe.descent) / 2.0;
      break;
    case VAlign::Baseline:
      dy = 0.0;
      break;
    case VAlign::Bottom:
      dy = -fe.descent;
      break;
  }
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -angle);
  cairo_move_to(cr, dx, dy);
  cairo_set_source_rgba(cr, color.r, color.g, color.b, color.a);
  cairo_show_text(cr, utf8.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
}

MeasuringContext::MeasuringContext()
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)),
      cr_(cairo_create(surface_)) {}

MeasuringContext::~MeasuringContext() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

}  // namespace spacearm::graphics::raster
