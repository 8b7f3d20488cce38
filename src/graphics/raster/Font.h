// A font face of a font file with its hinting, through FreeType alone: no fontconfig, no
// environment.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

typedef struct _cairo_font_face cairo_font_face_t;
typedef struct _cairo_font_options cairo_font_options_t;

namespace spacearm::graphics::raster {

// How glyphs are fitted to the pixel grid: part of the font, not of the text code.
enum class Hinting {
  // No hinting, no hinted metrics: advances linear in the size, the same on PNG, SVG and PDF
  // surfaces and at any device scale (the figures).
  None,
  // FreeType's light auto-hinting (vertical only) with hinted metrics, advances in whole pixels:
  // crisp at small pixel sizes (the frames' captions).
  Slight,
};

// A cairo font face and the font options it is drawn with (grey antialiasing, the hinting).
// The face is made on a FreeType library of our own, made as FT_Init_FreeType does less
// FT_Set_Default_Properties, which would read FREETYPE_PROPERTIES from the environment; so the
// same font file gives the same pixels whatever the system's font configuration.
class Font {
 public:
  // DejaVu Sans, regular or bold, as embedded in the program (assets/fonts/).
  explicit Font(Hinting hinting, bool bold = false);
  // A font file (read once; its bytes are kept with the face). Throws std::runtime_error naming
  // FreeType and the path when it cannot be loaded.
  Font(const std::filesystem::path& file, Hinting hinting);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  const std::string& name() const { return name_; }
  cairo_font_face_t* face() const { return face_; }
  const cairo_font_options_t* options() const { return options_; }

 private:
  std::string name_;
  cairo_font_face_t* face_ = nullptr;
  cairo_font_options_t* options_ = nullptr;
};

// The bytes of the embedded DejaVu Sans, regular or bold.
std::string_view bundledFont(bool bold);

}  // namespace spacearm::graphics::raster
