// A font for frame captions: a cairo font face with slight hinting.
#include "graphics/render/Font.h"

#include <cairo-ft.h>
#include <cairo.h>

#include "graphics/raster/FontFace.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

// Slight (vertical-only) hinting from FreeType's auto-hinter's light mode.
constexpr int kLoadFlags = FT_LOAD_TARGET_LIGHT;

}  // namespace

Font::Font() : path_("DejaVuSans.ttf (bundled)") {
  try {
    face_ = raster::fontFace(raster::bundledFont(false), kLoadFlags, path_);
  } catch (const std::exception& e) {
    throw RenderError(e.what());
  }
  makeOptions();
}

Font::Font(const std::string& path) : path_(path) {
  try {
    face_ = raster::fontFaceFromFile(path, kLoadFlags);
  } catch (const std::exception& e) {
    throw RenderError(std::string(e.what()) + " (loading font " + path + ")");
  }
  makeOptions();
}

Font::~Font() {
  cairo_font_options_destroy(options_);
  if (face_) cairo_font_face_destroy(face_);
}

void Font::makeOptions() {
  options_ = cairo_font_options_create();
  cairo_font_options_set_antialias(options_, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_subpixel_order(options_, CAIRO_SUBPIXEL_ORDER_DEFAULT);
  cairo_font_options_set_hint_style(options_, CAIRO_HINT_STYLE_SLIGHT);
  cairo_font_options_set_hint_metrics(options_, CAIRO_HINT_METRICS_ON);
}

}  // namespace spacearm::graphics::render
