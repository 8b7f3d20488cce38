// Text extents and anchored drawing through cairo's glyph API on the FreeType faces.
#include "report/plot/Text.h"

#include <string>

#include "report/plot/TextFormat.h"

namespace spacearm::plot {

double Text::width(std::string_view s, const TextStyle& style) const {
  if (s.empty()) return 0.0;
  const std::string t = sanitizeUtf8(s);
  cairo_save(cr_);
  fonts_.use(cr_, style.size, style.bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, t.c_str(), &e);
  cairo_restore(cr_);
  return e.x_advance;
}

double Text::ascent(const TextStyle& style) const {
  cairo_save(cr_);
  fonts_.use(cr_, style.size, style.bold);
  cairo_font_extents_t e;
  cairo_font_extents(cr_, &e);
  cairo_restore(cr_);
  return e.ascent;
}

double Text::descent(const TextStyle& style) const {
  cairo_save(cr_);
  fonts_.use(cr_, style.size, style.bold);
  cairo_font_extents_t e;
  cairo_font_extents(cr_, &e);
  cairo_restore(cr_);
  return e.descent;
}

void Text::draw(std::string_view s, double x, double y, const TextStyle& style, HAlign h, VAlign v,
                double angle) const {
  if (s.empty()) return;
  const std::string t = sanitizeUtf8(s);
  cairo_save(cr_);
  fonts_.use(cr_, style.size, style.bold);
  cairo_font_extents_t fe;
  cairo_font_extents(cr_, &fe);
  cairo_text_extents_t te;
  cairo_text_extents(cr_, t.c_str(), &te);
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
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -angle);
  cairo_move_to(cr_, dx, dy);
  cairo_set_source_rgba(cr_, style.color.r, style.color.g, style.color.b, style.color.a);
  cairo_show_text(cr_, t.c_str());
  cairo_new_path(cr_);
  cairo_restore(cr_);
}

Measurer::Measurer(const Fonts& fonts)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)),
      cr_(cairo_create(surface_)),
      text_(cr_, fonts) {}

Measurer::~Measurer() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

}  // namespace spacearm::plot
