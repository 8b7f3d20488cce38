// Cairo text with fixed font options (grey antialiasing, slight hinting, hinted metrics).
#include "report/render/Text.h"

#include <cairo.h>

#include "report/render/CairoImage.h"
#include "report/render/RenderError.h"

namespace spacearm::render {

namespace {

void setFont(cairo_t* cr, const Font& font, double sizePx) {
  cairo_set_font_face(cr, font.cairoFace());
  cairo_set_font_size(cr, sizePx);
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_subpixel_order(o, CAIRO_SUBPIXEL_ORDER_DEFAULT);
  cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_SLIGHT);
  cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_ON);
  cairo_set_font_options(cr, o);
  cairo_font_options_destroy(o);
}

}  // namespace

void drawText(Image& image, const Font& font, const std::vector<TextItem>& items) {
  if (items.empty() || image.empty()) return;
  cairo_surface_t* s = detail::toCairoSurface(image);
  cairo_t* cr = cairo_create(s);
  for (const TextItem& it : items) {
    setFont(cr, font, it.style.sizePx);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, it.text.c_str(), &ext);
    double x = it.x;
    if (it.style.align == Align::Center) x -= ext.x_advance / 2;
    if (it.style.align == Align::Right) x -= ext.x_advance;
    const Rgba8 c = it.style.color;
    cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
    cairo_move_to(cr, x, it.baselineY);
    cairo_show_text(cr, it.text.c_str());
  }
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw RenderError(std::string("Cairo: drawing text failed: ") + cairo_status_to_string(st));
  }
  image = detail::fromCairoSurface(s);
  cairo_surface_destroy(s);
}

TextMetrics measureText(const Font& font, const std::string& text, double sizePx) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
  cairo_t* cr = cairo_create(s);
  setFont(cr, font, sizePx);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_font_extents_t fext;
  cairo_font_extents(cr, &fext);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  TextMetrics m;
  m.width = ext.x_advance;
  m.ascent = fext.ascent;
  m.descent = fext.descent;
  return m;
}

}  // namespace spacearm::render
