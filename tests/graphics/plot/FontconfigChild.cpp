// Child of FontconfigTest: a sample figure through the bundled fonts, and a control text
// through cairo's fontconfig-backed "toy" API, both as PNG into the folder given.
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <cstdio>
#include <exception>
#include <filesystem>

#include "SampleFigures.h"
#include "base/AtomicFile.h"
#include "graphics/plot/Output.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  try {
    const spacearm::graphics::plot::Fonts fonts;
    spacearm::base::writeFileAtomic(dir / "figure.png",
                                    spacearm::graphics::plot::renderPng(
                                        spacearm::graphics::plot::samples::trajectory(), fonts));
    // The control: the same kind of text set by family name, which fontconfig resolves.
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 320, 60);
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 20);
    cairo_move_to(cr, 10, 40);
    cairo_show_text(cr, "time t (s) \u03C4\u2082 \u22120.25");
    cairo_destroy(cr);
    const auto toy = (dir / "toy.png").string();
    const cairo_status_t st = cairo_surface_write_to_png(s, toy.c_str());
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write toy.png");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  // The toy API's font cache (cairo) and configuration (fontconfig) are static: released here so
  // that the sanitizer build's leak check sees none (docs/sanitizers.md).
  cairo_debug_reset_static_data();
  FcFini();
  return 0;
}
