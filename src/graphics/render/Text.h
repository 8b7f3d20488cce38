// UTF-8 text drawn onto Images with a Font, and its measurement: a front end of raster/Text.h.
#pragma once

#include <string>
#include <vector>

#include "graphics/raster/Image.h"
#include "graphics/raster/Text.h"
#include "graphics/render/Font.h"

namespace spacearm::graphics::render {

using Align = raster::HAlign;

struct TextStyle {
  double sizePx = 14;
  raster::Rgba8 color = raster::Rgba8{34, 34, 38, 255};
  Align align = Align::Left;
};

// One line of text: x is its left edge, centre or right edge (by align), y its baseline.
struct TextItem {
  std::string text;
  double x = 0, baselineY = 0;
  TextStyle style;
};

void drawText(raster::Image& image, const Font& font, const std::vector<TextItem>& items);

struct TextMetrics {
  double width = 0;    // advance of the line
  double ascent = 0;   // of the font at this size, above the baseline
  double descent = 0;  // below the baseline
};
TextMetrics measureText(const Font& font, const std::string& text, double sizePx);

}  // namespace spacearm::graphics::render
