// The bundled fonts, loaded through FreeType with explicit rendering options (no fontconfig).
#pragma once

#include <cairo.h>

#include <filesystem>

namespace spacearm::plot {

// The assets folder of the source tree (SPACEARM_SOURCE_DIR/assets), fixed at compile time:
// the default for callers that do not pass their own.
std::filesystem::path defaultAssetsDir();

// DejaVu Sans regular and bold from <assets>/fonts/, opened with FT_New_Face on a FreeType
// library of our own (default modules, no FREETYPE_PROPERTIES from the environment) and wrapped
// with cairo_ft_font_face_create_for_ft_face. Text set with these faces never goes through
// fontconfig, and the font options below are set on every context, so neither the system's
// font configuration nor its defaults change a figure.
class Fonts {
 public:
  explicit Fonts(const std::filesystem::path& assets_dir = defaultAssetsDir());
  ~Fonts();
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  cairo_font_face_t* face(bool bold) const { return bold ? bold_ : regular_; }

  // Grey antialiasing, no hinting, no hinted metrics: glyph advances are then linear in the
  // size, the same on the PNG, SVG and PDF surfaces and at any device scale.
  const cairo_font_options_t* options() const { return options_; }

  // Selects the face and size on cr and sets the options.
  void use(cairo_t* cr, double size, bool bold) const;

 private:
  cairo_font_face_t* regular_ = nullptr;
  cairo_font_face_t* bold_ = nullptr;
  cairo_font_options_t* options_ = nullptr;
};

}  // namespace spacearm::plot
