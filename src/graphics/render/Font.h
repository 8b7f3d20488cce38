// A font file loaded through FreeType (never fontconfig) with explicit hinting, for Cairo text.
#pragma once

#include <string>

typedef struct _cairo_font_face cairo_font_face_t;
typedef struct _cairo_font_options cairo_font_options_t;

namespace spacearm::graphics::render {

// Text is antialiased in grey with slight hinting and hinted metrics, fixed here, and loaded
// through FreeType alone (raster/FontFace.h), so that the same font file gives the same pixels
// whatever the system's font configuration or environment.
class Font {
 public:
  // The bundled DejaVu Sans, as embedded in the program.
  Font();
  // A font file. Throws RenderError naming FreeType and the path when it cannot be loaded.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  const std::string& path() const { return path_; }
  cairo_font_face_t* cairoFace() const { return face_; }
  // Grey antialiasing, slight hinting, hinted metrics (advances in whole pixels).
  const cairo_font_options_t* options() const { return options_; }

 private:
  void makeOptions();

  std::string path_;
  cairo_font_face_t* face_ = nullptr;
  cairo_font_options_t* options_ = nullptr;
};

}  // namespace spacearm::graphics::render
