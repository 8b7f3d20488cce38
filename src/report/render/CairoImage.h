// Images as Cairo image surfaces and back, for PNG coding and text drawing (internal).
#pragma once

#include <cairo.h>

#include "report/render/Image.h"

namespace spacearm::render::detail {

// A new surface holding the image: RGB24 when the image is opaque, else premultiplied ARGB32.
// The caller owns it (cairo_surface_destroy).
cairo_surface_t* toCairoSurface(const Image& image);
// The surface's pixels, un-premultiplied.
Image fromCairoSurface(cairo_surface_t* surface);

}  // namespace spacearm::render::detail
