// Figures to PNG, SVG and PDF bytes and files: one drawing, three surfaces, deterministic bytes.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Fonts.h"
#include "graphics/raster/Image.h"

namespace spacearm::graphics::plot {

// The figure drawn on an opaque white image at `scale` device pixels per pt (2: sharp on
// high-density screens and pages). Page point (x, y) of the layout is pixel (scale x, scale y).
raster::Image renderImage(const Figure& fig, const Fonts& fonts, double scale = 2.0);

// The same as PNG bytes (8-bit RGB), as SVG text (1 pt of the layout = 1 px) and as PDF
// (1 pt = 1 pt). Identical input gives identical bytes: the PDF has no creation date, and the
// SVG's ids, which cairo numbers from process-wide counters, are renumbered in document order.
std::string renderPng(const Figure& fig, const Fonts& fonts, double scale = 2.0);
std::string renderSvg(const Figure& fig, const Fonts& fonts);
std::string renderPdf(const Figure& fig, const Fonts& fonts);

// Renumbers cairo's "surfaceN" / "imageN" / "patternN" / "maskN" / "clipN" / "glyphN-M" ids
// (and their "#" and "url(#)" references) in order of first appearance.
std::string canonicalSvgIds(std::string_view svg);

struct SavedFigure {
  std::filesystem::path png, svg, pdf;
};

// Writes <stem>.png, <stem>.svg and <stem>.pdf (atomically each, files/AtomicFile.h); creates
// the folder.
SavedFigure saveFigure(const Figure& fig, const Fonts& fonts, const std::filesystem::path& stem,
                       double png_scale = 2.0);

}  // namespace spacearm::graphics::plot
