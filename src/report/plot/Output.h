// Figures to PNG, SVG and PDF bytes and files: one drawing, three surfaces, deterministic bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "report/plot/Figure.h"
#include "report/plot/Fonts.h"

namespace spacearm::plot {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8& x, const Rgba8& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
  friend bool operator!=(const Rgba8& x, const Rgba8& y) { return !(x == y); }
};

// A raster image (straight alpha) as drawn or as read back from a PNG.
class Image {
 public:
  Image() = default;
  Image(int width, int height, std::vector<Rgba8> pixels);
  int width() const { return width_; }
  int height() const { return height_; }
  Rgba8 pixel(int x, int y) const;  // throws std::out_of_range outside
  const std::vector<Rgba8>& pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgba8> pixels_;
};

// The figure drawn on an opaque white image at `scale` device pixels per pt (2: sharp on
// high-density screens and pages). Page point (x, y) of the layout is pixel (scale x, scale y).
Image renderImage(const Figure& fig, const Fonts& fonts, double scale = 2.0);

// The same as PNG bytes (8-bit RGB), as SVG text (1 pt of the layout = 1 px) and as PDF
// (1 pt = 1 pt). Identical input gives identical bytes: the PDF has no creation date, and the
// SVG's ids, which cairo numbers from process-wide counters, are renumbered in document order.
std::string renderPng(const Figure& fig, const Fonts& fonts, double scale = 2.0);
std::string renderSvg(const Figure& fig, const Fonts& fonts);
std::string renderPdf(const Figure& fig, const Fonts& fonts);

// Reads PNG bytes back (through cairo's PNG reader), for checking what was written.
Image decodePng(std::string_view png);

// Renumbers cairo's "surfaceN" / "imageN" / "patternN" / "maskN" / "clipN" / "glyphN-M" ids
// (and their "#" and "url(#)" references) in order of first appearance.
std::string canonicalSvgIds(std::string_view svg);

// Writes bytes to path through a temporary file in the same folder and a rename, so that a
// reader never sees half a file. Throws std::runtime_error on failure (the temporary removed).
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

struct SavedFigure {
  std::filesystem::path png, svg, pdf;
};

// Writes <stem>.png, <stem>.svg and <stem>.pdf (atomically each); creates the folder.
SavedFigure saveFigure(const Figure& fig, const Fonts& fonts, const std::filesystem::path& stem,
                       double png_scale = 2.0);

}  // namespace spacearm::plot
