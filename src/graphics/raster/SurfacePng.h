// PNG encoding of a Cairo image surface, tuned for figures and arm frames.
#pragma once

#include <cairo.h>

#include <string>

namespace spacearm::graphics::raster {

// RGB24 surfaces become 8-bit RGB, ARGB32 ones 8-bit RGBA (un-premultiplied), as Cairo's own
// writer does; no time stamp or other metadata, so the same pixels give the same bytes. No row
// filter, libdeflate at level 6: on flat-coloured figures and frames a little smaller than
// libpng's adaptive filters with zlib (what cairo_surface_write_to_png does) at a quarter of its
// time. Throws std::runtime_error for another surface format or an encoder failure.
std::string encodeSurfacePng(cairo_surface_t* surface);

// The same bytes as encodeSurfacePng for an RGB24 surface, with the surface's own memory as the
// filtered image (each row's 3-byte pixels packed in place over the 4-byte ones), so no second
// copy of the image is held: a tall figure is 11 MB less at its peak. The surface's pixels are
// garbage afterwards; for a surface drawn only to be encoded. Other formats: encodeSurfacePng.
std::string encodeSurfacePngConsuming(cairo_surface_t* surface);

}  // namespace spacearm::graphics::raster
