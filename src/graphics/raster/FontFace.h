// Cairo font faces of font files through FreeType alone: no fontconfig, no environment.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

typedef struct _cairo_font_face cairo_font_face_t;

namespace spacearm::graphics::raster {

// A cairo font face (a new reference) of a font's bytes, on a FreeType library of our own made
// as FT_Init_FreeType does less FT_Set_Default_Properties, which would read FREETYPE_PROPERTIES
// from the environment. `bytes` must outlive the face (embedded fonts live as long as the
// program). `load_flags` are the FT_LOAD_* flags cairo loads glyphs with (the hinting). Throws
// std::runtime_error naming `name`.
cairo_font_face_t* fontFace(std::string_view bytes, int load_flags, const std::string& name);

// The same from a font file (read once; its bytes are kept with the face).
cairo_font_face_t* fontFaceFromFile(const std::filesystem::path& file, int load_flags);

// DejaVu Sans, regular or bold, as embedded in the program (assets/fonts/).
std::string_view bundledFont(bool bold);

}  // namespace spacearm::graphics::raster
