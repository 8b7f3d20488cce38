// Images as Cairo image surfaces and back, for PNG coding and for drawing onto an Image.
#pragma once

#include <cairo.h>

#include "graphics/raster/Image.h"

namespace spacearm::graphics::raster {

// A new surface holding the image: RGB24 when the image is opaque, else premultiplied ARGB32.
// The caller owns it (cairo_surface_destroy). Throws std::runtime_error when cairo cannot make it.
cairo_surface_t* toCairoSurface(const Image& image);
// The pixels of an ARGB32 or RGB24 surface, un-premultiplied (std::runtime_error otherwise).
Image fromCairoSurface(cairo_surface_t* surface);

}  // namespace spacearm::graphics::raster
