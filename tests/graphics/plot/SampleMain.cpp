// Writes every sample figure as PNG, SVG and PDF into the folder given (for looking at them).
#include <cstdio>
#include <exception>

#include "SampleFigures.h"
#include "graphics/plot/Output.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const spacearm::graphics::plot::Fonts fonts;
    for (const auto& [stem, fig] : spacearm::graphics::plot::samples::all()) {
      const auto saved =
          spacearm::graphics::plot::saveFigure(fig, fonts, std::filesystem::path(argv[1]) / stem);
      std::printf("%s\n", saved.png.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
