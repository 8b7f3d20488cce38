// The figures' text: styles to font specs, UTF-8 made safe, then the shared text layer.
#include "graphics/plot/Text.h"

#include <string>

#include "graphics/plot/TextFormat.h"

namespace spacearm::graphics::plot {

double Text::width(std::string_view s, const TextStyle& style) const {
  if (s.empty()) return 0.0;
  return raster::textAdvance(cr_, fonts_.at(style.size, style.bold), sanitizeUtf8(s));
}

double Text::ascent(const TextStyle& style) const {
  return raster::fontExtents(cr_, fonts_.at(style.size, style.bold)).ascent;
}

double Text::descent(const TextStyle& style) const {
  return raster::fontExtents(cr_, fonts_.at(style.size, style.bold)).descent;
}

void Text::draw(std::string_view s, double x, double y, const TextStyle& style, HAlign h, VAlign v,
                double angle) const {
  if (s.empty()) return;
  const Color& c = style.color;
  raster::drawText(cr_, fonts_.at(style.size, style.bold), sanitizeUtf8(s), x, y, h, v, angle,
                   {c.r, c.g, c.b, c.a});
}

}  // namespace spacearm::graphics::plot
