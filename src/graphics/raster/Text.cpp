// Text extents and anchored drawing through cairo's text API on the FreeType faces.
#include "graphics/raster/Text.h"

#include <stdexcept>

#include "graphics/raster/CairoImage.h"
#include "graphics/raster/Utf8.h"

namespace spacearm::graphics::raster {

namespace {

void selectFont(cairo_t* cr, const TextStyle& style) {
  cairo_set_font_face(cr, style.font->face());
  cairo_set_font_size(cr, style.size);
  cairo_set_font_options(cr, style.font->options());
}

cairo_font_extents_t fontExtents(cairo_t* cr, const TextStyle& style) {
  cairo_save(cr);
  selectFont(cr, style);
  cairo_font_extents_t e;
  cairo_font_extents(cr, &e);
  cairo_restore(cr);
  return e;
}

// From the anchor down to the baseline.
double baselineOffset(VAlign v, const cairo_font_extents_t& fe) {
  switch (v) {
    case VAlign::Top:
      return fe.ascent;
    case VAlign::Middle:
      return (fe.ascent - fe.descent) / 2.0;
    case VAlign::Baseline:
      return 0.0;
    case VAlign::Bottom:
      return -fe.descent;
  }
  return 0.0;
}

}  // namespace

double Text::width(std::string_view utf8, const TextStyle& style) const {
  if (utf8.empty()) return 0.0;
  cairo_save(cr_);
  selectFont(cr_, style);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, sanitizeUtf8(utf8).c_str(), &e);
  cairo_restore(cr_);
  return e.x_advance;
}

double Text::ascent(const TextStyle& style) const {
  return fontExtents(cr_, style).ascent;
}

double Text::descent(const TextStyle& style) const {
  return fontExtents(cr_, style).descent;
}

void Text::draw(std::string_view utf8, double x, double y, const TextStyle& style, HAlign h,
                VAlign v, double angle) const {
  if (utf8.empty()) return;
  const std::string s = sanitizeUtf8(utf8);
  cairo_save(cr_);
  selectFont(cr_, style);
  cairo_font_extents_t fe;
  cairo_font_extents(cr_, &fe);
  cairo_text_extents_t te;
  cairo_text_extents(cr_, s.c_str(), &te);
  double dx = 0.0;
  if (h == HAlign::Center) dx = -te.x_advance / 2.0;
  if (h == HAlign::Right) dx = -te.x_advance;
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -angle);
  cairo_move_to(cr_, dx, baselineOffset(v, fe));
  const UnitRgba& c = style.color;
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
  cairo_show_text(cr_, s.c_str());
  cairo_new_path(cr_);
  cairo_restore(cr_);
}

Measurer::Measurer()
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)),
      cr_(cairo_create(surface_)),
      text_(cr_) {}

Measurer::~Measurer() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void drawText(Image& image, const std::vector<TextItem>& items) {
  if (items.empty() || image.empty()) return;
  cairo_surface_t* s = toCairoSurface(image);
  cairo_t* cr = cairo_create(s);
  const Text text(cr);
  for (const TextItem& it : items)
    text.draw(it.text, it.x, it.baselineY, it.style, it.align, VAlign::Baseline);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error(std::string("cairo: drawing text failed: ") +
                             cairo_status_to_string(st));
  }
  image = fromCairoSurface(s);
  cairo_surface_destroy(s);
}

TextMetrics measureText(const Font& font, std::string_view utf8, double size) {
  const Measurer m;
  const TextStyle style{&font, size, {}};
  return {m.text().width(utf8, style), m.text().ascent(style), m.text().descent(style)};
}

}  // namespace spacearm::graphics::raster
