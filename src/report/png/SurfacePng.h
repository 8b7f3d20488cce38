// PNG encoding of a Cairo image surface, tuned for figures and arm frames.
#pragma once

#include <cairo.h>

#include <string>

namespace spacearm::png {

// RGB24 surfaces become 8-bit RGB, ARGB32 ones 8-bit RGBA (un-premultiplied), as Cairo's own
// writer does; no time stamp or other metadata, so the same pixels give the same bytes. No row
// filter at zlib level 6: on flat-coloured figures and frames that is as small as libpng's
// adaptive filters (what cairo_surface_write_to_png uses) in half the time. Throws
// std::runtime_error for another surface format or an encoder failure.
std::string encodeSurfacePng(cairo_surface_t* surface);

}  // namespace spacearm::png
