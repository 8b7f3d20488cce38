// Conversion between Images and Cairo image surfaces (premultiplied ARGB32 or RGB24).
#include "graphics/raster/CairoImage.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace spacearm::graphics::raster {

cairo_surface_t* toCairoSurface(const Image& image) {
  const bool opaque = image.opaque();
  cairo_surface_t* s = cairo_image_surface_create(opaque ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32,
                                                  image.width(), image.height());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("Cairo: cannot create a " + std::to_string(image.width()) + "x" +
                             std::to_string(image.height()) + " image surface");
  }
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height(); ++y) {
    const std::uint8_t* src = image.row(y);
    auto* dst = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < image.width(); ++x) {
      const std::uint32_t r = src[4 * x], g = src[4 * x + 1], b = src[4 * x + 2],
                          a = src[4 * x + 3];
      if (opaque) {
        dst[x] = 0xFF000000u | (r << 16) | (g << 8) | b;
      } else {
        // Premultiply with rounding.
        const std::uint32_t pr = (r * a + 127) / 255, pg = (g * a + 127) / 255,
                            pb = (b * a + 127) / 255;
        dst[x] = (a << 24) | (pr << 16) | (pg << 8) | pb;
      }
    }
  }
  cairo_surface_mark_dirty(s);
  return s;
}

Image fromCairoSurface(cairo_surface_t* s) {
  cairo_surface_flush(s);
  const cairo_format_t format = cairo_image_surface_get_format(s);
  if (format != CAIRO_FORMAT_ARGB32 && format != CAIRO_FORMAT_RGB24) {
    throw std::runtime_error("Cairo: only ARGB32 and RGB24 image surfaces can be read");
  }
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    const auto* src =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    std::uint8_t* dst = out.row(y);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = src[x];
      std::uint32_t a = format == CAIRO_FORMAT_RGB24 ? 255 : (p >> 24);
      std::uint32_t r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      if (a != 255 && a != 0) {
        r = std::min<std::uint32_t>(255, (r * 255 + a / 2) / a);
        g = std::min<std::uint32_t>(255, (g * 255 + a / 2) / a);
        b = std::min<std::uint32_t>(255, (b * 255 + a / 2) / a);
      }
      dst[4 * x] = static_cast<std::uint8_t>(r);
      dst[4 * x + 1] = static_cast<std::uint8_t>(g);
      dst[4 * x + 2] = static_cast<std::uint8_t>(b);
      dst[4 * x + 3] = static_cast<std::uint8_t>(a);
    }
  }
  return out;
}

}  // namespace spacearm::graphics::raster
