// Caption text through the shared text layer (raster/Text.h), drawn on a surface of the Image.
#include "graphics/render/Text.h"

#include <cairo.h>

#include "graphics/raster/CairoImage.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

raster::FontSpec fontAt(const Font& font, double sizePx) {
  return raster::FontSpec{font.cairoFace(), font.options(), sizePx};
}

}  // namespace

void drawText(raster::Image& image, const Font& font, const std::vector<TextItem>& items) {
  if (items.empty() || image.empty()) return;
  cairo_surface_t* s = raster::toCairoSurface(image);
  cairo_t* cr = cairo_create(s);
  for (const TextItem& it : items) {
    const raster::Rgba8 c = it.style.color;
    raster::drawText(cr, fontAt(font, it.style.sizePx), it.text, it.x, it.baselineY, it.style.align,
                     raster::VAlign::Baseline, 0.0,
                     {c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0});
  }
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw RenderError(std::string("Cairo: drawing text failed: ") + cairo_status_to_string(st));
  }
  image = raster::fromCairoSurface(s);
  cairo_surface_destroy(s);
}

TextMetrics measureText(const Font& font, const std::string& text, double sizePx) {
  const raster::MeasuringContext m;
  const raster::FontExtents e = raster::fontExtents(m.get(), fontAt(font, sizePx));
  TextMetrics out;
  out.width = raster::textAdvance(m.get(), fontAt(font, sizePx), text);
  out.ascent = e.ascent;
  out.descent = e.descent;
  return out;
}

}  // namespace spacearm::graphics::render
