// PNG bytes of Images and back: the writer of SurfacePng.h (libdeflate, no time stamps: same
// pixels, same bytes) and Cairo's reader.
#pragma once

#include <string>
#include <string_view>

#include "graphics/raster/Image.h"

namespace spacearm::graphics::raster {

// Opaque images are written as 8-bit RGB, others as 8-bit RGBA. Throws std::runtime_error for
// an empty image or an encoder failure.
std::string encodePng(const Image& image);

// Any PNG cairo reads (8-bit RGB(A) and what it converts); std::runtime_error when it cannot.
Image decodePng(std::string_view png);

}  // namespace spacearm::graphics::raster
