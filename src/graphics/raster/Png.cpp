// PNG through SurfacePng's writer and Cairo's stream reader, by way of Cairo image surfaces.
#include "graphics/raster/Png.h"

#include <cairo.h>

#include <cstring>
#include <stdexcept>

#include "graphics/raster/CairoImage.h"
#include "graphics/raster/SurfacePng.h"

namespace spacearm::graphics::raster {

namespace {

struct ReadCursor {
  std::string_view bytes;
  std::size_t at = 0;
};

cairo_status_t readFromView(void* closure, unsigned char* data, unsigned int length) {
  auto* c = static_cast<ReadCursor*>(closure);
  if (c->bytes.size() - c->at < length) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, c->bytes.data() + c->at, length);
  c->at += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string encodePng(const Image& image) {
  if (image.empty()) throw std::runtime_error("encodePng: the image is empty");
  cairo_surface_t* s = toCairoSurface(image);
  try {
    std::string png = encodeSurfacePngConsuming(s);
    cairo_surface_destroy(s);
    return png;
  } catch (...) {
    cairo_surface_destroy(s);
    throw;
  }
}

Image decodePng(std::string_view png) {
  ReadCursor cursor{png, 0};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(readFromView, &cursor);
  const cairo_status_t st = cairo_surface_status(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error(std::string("cairo: reading PNG: ") + cairo_status_to_string(st));
  }
  try {
    Image out = fromCairoSurface(s);
    cairo_surface_destroy(s);
    return out;
  } catch (...) {
    cairo_surface_destroy(s);
    throw;
  }
}

}  // namespace spacearm::graphics::raster
