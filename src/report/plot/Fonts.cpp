// FreeType library and faces, their cairo font faces, and the fixed font options.
#include "report/plot/Fonts.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_MODULE_H

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

#ifndef SPACEARM_PLOT_DEFAULT_ASSETS
#error "SPACEARM_PLOT_DEFAULT_ASSETS must be defined by the build"
#endif

namespace spacearm::plot {
namespace {

// FreeType calls on one library must not overlap (FT_New_Face, FT_Done_Face).
std::mutex& freetypeMutex() {
  static std::mutex m;
  return m;
}

void* ftAlloc(FT_Memory, long size) {
  return std::malloc(static_cast<std::size_t>(size));
}
void ftFree(FT_Memory, void* block) {
  std::free(block);
}
void* ftRealloc(FT_Memory, long, long new_size, void* block) {
  return std::realloc(block, static_cast<std::size_t>(new_size));
}

// One library for the process, kept to its end (cairo may hold faces in its caches until
// then). Made as FT_Init_FreeType does, less FT_Set_Default_Properties, which would read the
// FREETYPE_PROPERTIES environment variable.
FT_Library library() {
  static FT_Library lib = [] {
    static FT_MemoryRec_ memory{nullptr, ftAlloc, ftFree, ftRealloc};
    FT_Library l = nullptr;
    if (FT_New_Library(&memory, &l) != 0) throw std::runtime_error("FreeType: FT_New_Library");
    FT_Add_Default_Modules(l);
    return l;
  }();
  return lib;
}

const cairo_user_data_key_t kFaceKey{};

void doneFace(void* face) {
  std::lock_guard lock(freetypeMutex());
  FT_Done_Face(static_cast<FT_Face>(face));
}

cairo_font_face_t* loadFace(const std::filesystem::path& file) {
  FT_Face face = nullptr;
  {
    std::lock_guard lock(freetypeMutex());
    FT_Library lib = library();
    if (FT_New_Face(lib, file.string().c_str(), 0, &face) != 0)
      throw std::runtime_error("cannot load font " + file.string());
  }
  cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(face, FT_LOAD_NO_HINTING);
  // The FT_Face lives as long as cairo's font face: freed by the destroy callback.
  if (cairo_font_face_set_user_data(cf, &kFaceKey, face, doneFace) != CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cf);
    doneFace(face);
    throw std::runtime_error("cairo: cannot attach the FreeType face");
  }
  if (cairo_font_face_status(cf) != CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cf);
    throw std::runtime_error("cairo: cannot make a font face of " + file.string());
  }
  return cf;
}

}  // namespace

std::filesystem::path defaultAssetsDir() {
  return SPACEARM_PLOT_DEFAULT_ASSETS;
}

Fonts::Fonts(const std::filesystem::path& assets_dir) {
  const auto dir = assets_dir / "fonts";
  regular_ = loadFace(dir / "DejaVuSans.ttf");
  try {
    bold_ = loadFace(dir / "DejaVuSans-Bold.ttf");
  } catch (...) {
    cairo_font_face_destroy(regular_);
    throw;
  }
  options_ = cairo_font_options_create();
  cairo_font_options_set_antialias(options_, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options_, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options_, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_subpixel_order(options_, CAIRO_SUBPIXEL_ORDER_RGB);
}

Fonts::~Fonts() {
  cairo_font_options_destroy(options_);
  cairo_font_face_destroy(bold_);
  cairo_font_face_destroy(regular_);
}

void Fonts::use(cairo_t* cr, double size, bool bold) const {
  cairo_set_font_face(cr, face(bold));
  cairo_set_font_size(cr, size);
  cairo_set_font_options(cr, options_);
}

}  // namespace spacearm::plot
