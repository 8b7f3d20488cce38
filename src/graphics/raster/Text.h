// One line of text measured and drawn, anchored and rotated, on a cairo context or an Image: the
// one text code of the figures (plot/) and the frames' captions (render/).
#pragma once

#include <cairo.h>

#include <string>
#include <string_view>
#include <vector>

#include "graphics/raster/Font.h"
#include "graphics/raster/Image.h"

namespace spacearm::graphics::raster {

// Components in [0, 1], straight alpha.
struct UnitRgba {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
  static UnitRgba of(Rgba8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0}; }
};

// A font at a size in a colour.
struct TextStyle {
  const Font* font = nullptr;
  double size = 10.0;  // in the context's user units (pt for figures, pixels for frames)
  UnitRgba color;
};

enum class HAlign { Left, Center, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };  // by the font's ascent and descent

// Text on one cairo context; cr's state is kept. Sizes are of the font design (ascent,
// descent), not of the ink, so that labels of different digits line up. Invalid UTF-8 is drawn
// as U+FFFD.
class Text {
 public:
  explicit Text(cairo_t* cr) : cr_(cr) {}

  double width(std::string_view utf8, const TextStyle& style) const;  // the advance
  double ascent(const TextStyle& style) const;
  double descent(const TextStyle& style) const;
  double height(const TextStyle& style) const { return ascent(style) + descent(style); }

  // Draws the line with its anchor (h, v) at (x, y), turned by angle (radians, counter-clockwise
  // on the page: pi/2 reads bottom to top).
  void draw(std::string_view utf8, double x, double y, const TextStyle& style, HAlign h, VAlign v,
            double angle = 0.0) const;

 private:
  cairo_t* cr_;
};

// Text on a context for measuring only (a 1x1 image surface), before any surface of the right
// size exists. Measures agree with every surface of the same font options.
class Measurer {
 public:
  Measurer();
  ~Measurer();
  Measurer(const Measurer&) = delete;
  Measurer& operator=(const Measurer&) = delete;
  const Text& text() const { return text_; }

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
  Text text_;
};

// One line of text on an Image: x is its left edge, centre or right edge (by align), y its
// baseline.
struct TextItem {
  std::string text;
  double x = 0, baselineY = 0;
  TextStyle style;
  HAlign align = HAlign::Left;
};

// Throws std::runtime_error when cairo fails.
void drawText(Image& image, const std::vector<TextItem>& items);

struct TextMetrics {
  double width = 0;    // advance of the line
  double ascent = 0;   // of the font at this size, above the baseline
  double descent = 0;  // below the baseline
};
TextMetrics measureText(const Font& font, std::string_view utf8, double size);

}  // namespace spacearm::graphics::raster
