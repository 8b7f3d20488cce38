// One figure's page context: its image's CSS size (from the file's pixels and density) and the
// links to its full-size image and its SVG and PDF.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "report/pages/FigureView.h"

namespace spacearm::report {

struct PixelSize {
  int width = 0, height = 0;
};

// The pixel size of a PNG (its IHDR) or a WebP (VP8X, VP8 or VP8L header) file; nullopt for a
// file that is missing, short, or neither.
std::optional<PixelSize> imagePixelSize(const std::filesystem::path& file);

// The figure view of the image at page_dir / src (src relative to the page): its CSS size
// (pixels / density, rounded), and its svg / pdf when <stem>.svg / <stem>.pdf are beside the
// image. Throws std::invalid_argument naming the file when its size cannot be read or
// density <= 0.
FigureView figureContext(const std::filesystem::path& page_dir, const std::string& src,
                         const std::string& alt, const std::string& caption, double density);

}  // namespace spacearm::report
