// One line of text on a cairo context, measured and drawn: the one implementation behind the
// figures' labels (plot/Text.h) and the frames' captions (render/Text.h).
#pragma once

// The two front ends stay only as their layers' vocabularies (pt sizes, bold and Color on a
// figure's context; pixel sizes and Rgba8 items onto an Image); neither measures nor draws.

#include <cairo.h>

#include <string>

namespace spacearm::graphics::raster {

// A face at a size with its font options. The hinting is a parameter of the font, not of the
// text code: the face's FreeType load flags (raster/FontFace.h) and the options' hint style and
// hint metrics. The figures use none (advances linear in the size, the same on every surface),
// the captions slight hinting with hinted metrics (crisp at small pixel sizes).
struct FontSpec {
  cairo_font_face_t* face = nullptr;
  const cairo_font_options_t* options = nullptr;
  double size = 10.0;  // in the context's user units
};

// Components in [0, 1], straight alpha.
struct UnitRgba {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};

enum class HAlign { Left, Center, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };  // by the font's ascent and descent

// Of the font design, not of the ink, so that labels of different digits line up.
struct FontExtents {
  double ascent = 0.0, descent = 0.0;
};

// Selects the face, size and options on cr (left selected).
void selectFont(cairo_t* cr, const FontSpec& font);

// The advance of the UTF-8 line (cr's state is kept).
double textAdvance(cairo_t* cr, const FontSpec& font, const std::string& utf8);
FontExtents fontExtents(cairo_t* cr, const FontSpec& font);

// Draws the line with its anchor (h, v) at (x, y), turned by angle (radians, counter-clockwise
// on the page: pi/2 reads bottom to top). cr's state is kept.
void drawText(cairo_t* cr, const FontSpec& font, const std::string& utf8, double x, double y,
              HAlign h, VAlign v, double angle, const UnitRgba& color);

// A context for measuring only (a 1x1 image surface), before any surface of the right size
// exists. Measures agree with every surface of the same font options.
class MeasuringContext {
 public:
  MeasuringContext();
  ~MeasuringContext();
  MeasuringContext(const MeasuringContext&) = delete;
  MeasuringContext& operator=(const MeasuringContext&) = delete;
  cairo_t* get() const { return cr_; }

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

}  // namespace spacearm::graphics::raster
