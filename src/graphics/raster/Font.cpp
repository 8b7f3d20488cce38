// One FreeType library for the process, its faces, their cairo font faces and font options.
#include "graphics/raster/Font.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_MODULE_H

#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "base/EmbeddedResources.h"

namespace spacearm::graphics::raster {

namespace {

// FreeType calls on one library must not overlap (FT_New_Memory_Face, FT_Done_Face).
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

// Kept to the end of the process: cairo may hold faces in its caches until then.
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

// What a cairo font face holds on to: the FreeType face, and the bytes of a file it read.
struct FaceOwner {
  FT_Face face = nullptr;
  std::string bytes;
};

void releaseFace(void* p) {
  auto* owner = static_cast<FaceOwner*>(p);
  {
    std::lock_guard lock(freetypeMutex());
    FT_Done_Face(owner->face);
  }
  delete owner;
}

const cairo_user_data_key_t kOwnerKey{};

cairo_font_face_t* makeFace(std::unique_ptr<FaceOwner> owner, std::string_view bytes,
                            int load_flags, const std::string& name) {
  {
    std::lock_guard lock(freetypeMutex());
    const FT_Error err =
        FT_New_Memory_Face(library(), reinterpret_cast<const FT_Byte*>(bytes.data()),
                           static_cast<FT_Long>(bytes.size()), 0, &owner->face);
    if (err != 0)
      throw std::runtime_error("FreeType: cannot load the font " + name + " (error " +
                               std::to_string(err) + ")");
  }
  cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(owner->face, load_flags);
  if (cairo_font_face_status(cf) != CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cf);
    releaseFace(owner.release());
    throw std::runtime_error("cairo: cannot make a font face of " + name);
  }
  // The FT_Face (and the bytes) live as long as cairo's font face: freed by the callback.
  if (cairo_font_face_set_user_data(cf, &kOwnerKey, owner.get(), releaseFace) !=
      CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cf);
    releaseFace(owner.release());
    throw std::runtime_error("cairo: cannot attach the FreeType face of " + name);
  }
  owner.release();
  return cf;
}

// The FT_LOAD_* flags cairo loads glyphs with, and the matching font options.
int loadFlags(Hinting hinting) {
  return hinting == Hinting::None ? FT_LOAD_NO_HINTING : FT_LOAD_TARGET_LIGHT;
}

cairo_font_options_t* fontOptions(Hinting hinting) {
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
  if (hinting == Hinting::None) {
    cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_subpixel_order(o, CAIRO_SUBPIXEL_ORDER_RGB);
  } else {
    cairo_font_options_set_subpixel_order(o, CAIRO_SUBPIXEL_ORDER_DEFAULT);
    cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_SLIGHT);
    cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_ON);
  }
  return o;
}

}  // namespace

Font::Font(Hinting hinting, bool bold)
    : name_(bold ? "DejaVuSans-Bold.ttf (bundled)" : "DejaVuSans.ttf (bundled)") {
  face_ = makeFace(std::make_unique<FaceOwner>(), bundledFont(bold), loadFlags(hinting), name_);
  options_ = fontOptions(hinting);
}

Font::Font(const std::filesystem::path& file, Hinting hinting) : name_(file.string()) {
  auto owner = std::make_unique<FaceOwner>();
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) throw std::runtime_error("FreeType: cannot read the font file " + name_);
  owner->bytes = s.str();
  const std::string_view bytes = owner->bytes;
  face_ = makeFace(std::move(owner), bytes, loadFlags(hinting), name_);
  options_ = fontOptions(hinting);
}

Font::~Font() {
  cairo_font_options_destroy(options_);
  cairo_font_face_destroy(face_);
}

std::string_view bundledFont(bool bold) {
  const char* path = bold ? "assets/fonts/DejaVuSans-Bold.ttf" : "assets/fonts/DejaVuSans.ttf";
  const auto bytes = base::embeddedResource(path);
  if (!bytes) throw std::logic_error(std::string("not embedded: ") + path);
  return *bytes;
}

}  // namespace spacearm::graphics::raster
