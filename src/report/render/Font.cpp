// FreeType face -> cairo_ft font face, freed when Cairo drops its last reference.
#include "report/render/Font.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include "report/render/RenderError.h"

namespace spacearm::render {

namespace {

struct FtOwner {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
};

void destroyFtOwner(void* p) {
  auto* o = static_cast<FtOwner*>(p);
  if (o->face) FT_Done_Face(o->face);
  if (o->library) FT_Done_FreeType(o->library);
  delete o;
}

const cairo_user_data_key_t kFtOwnerKey = {0};

}  // namespace

Font::Font(const std::string& path) : path_(path) {
  auto* owner = new FtOwner;
  if (FT_Init_FreeType(&owner->library) != 0) {
    destroyFtOwner(owner);
    throw RenderError("FreeType: FT_Init_FreeType failed (loading font " + path + ")");
  }
  const FT_Error err = FT_New_Face(owner->library, path.c_str(), 0, &owner->face);
  if (err != 0) {
    owner->face = nullptr;
    destroyFtOwner(owner);
    throw RenderError("FreeType: cannot load the font file " + path + " (FT_New_Face error " +
                      std::to_string(err) + ")");
  }
  // Slight (vertical-only) hinting from FreeType's auto-hinter's light mode.
  face_ = cairo_ft_font_face_create_for_ft_face(owner->face, FT_LOAD_TARGET_LIGHT);
  if (cairo_font_face_status(face_) != CAIRO_STATUS_SUCCESS ||
      cairo_font_face_set_user_data(face_, &kFtOwnerKey, owner, destroyFtOwner) !=
          CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(face_);
    face_ = nullptr;
    destroyFtOwner(owner);
    throw RenderError("Cairo: cannot make a font face from " + path);
  }
}

Font::~Font() {
  if (face_) cairo_font_face_destroy(face_);
}

}  // namespace spacearm::render
