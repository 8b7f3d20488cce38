// The PNG writer against Cairo's own reader: exact pixels, same bytes, the formats it refuses.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "graphics/raster/SurfacePng.h"

namespace spacearm::graphics::raster {
namespace {

// A surface with a gradient, flat areas and (ARGB32) every alpha level.
cairo_surface_t* testSurface(cairo_format_t format, int w = 37, int h = 23) {
  cairo_surface_t* s = cairo_image_surface_create(format, w, h);  // odd sizes: row strides
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t a = format == CAIRO_FORMAT_ARGB32 ? (x * 7 + y * 11) % 256 : 255;
      auto c = [&](std::uint32_t v) { return v * a / 255; };  // premultiplied
      const std::uint32_t r = c((x * 7) % 256), g = c((y * 11) % 256), b = c(x < 18 ? 40 : 200);
      reinterpret_cast<std::uint32_t*>(data + y * stride)[x] = (a << 24) | (r << 16) | (g << 8) | b;
    }
  cairo_surface_mark_dirty(s);
  return s;
}

struct Cursor {
  const std::string* bytes;
  std::size_t pos;
};
cairo_status_t readFrom(void* closure, unsigned char* data, unsigned int length) {
  auto* c = static_cast<Cursor*>(closure);
  if (c->pos + length > c->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, c->bytes->data() + c->pos, length);
  c->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

std::uint32_t pixel(cairo_surface_t* s, int x, int y) {
  const unsigned char* data = cairo_image_surface_get_data(s);
  return reinterpret_cast<const std::uint32_t*>(data + y * cairo_image_surface_get_stride(s))[x];
}

TEST(SurfacePng, CairoReadsBackTheSamePixels) {
  for (cairo_format_t format : {CAIRO_FORMAT_RGB24, CAIRO_FORMAT_ARGB32}) {
    cairo_surface_t* s = testSurface(format);
    const std::string png = encodeSurfacePng(s);
    ASSERT_EQ(png.substr(1, 3), "PNG");
    EXPECT_EQ(png, encodeSurfacePng(s));  // deterministic
    Cursor cursor{&png, 0};
    cairo_surface_t* back = cairo_image_surface_create_from_png_stream(readFrom, &cursor);
    ASSERT_EQ(cairo_surface_status(back), CAIRO_STATUS_SUCCESS);
    ASSERT_EQ(cairo_image_surface_get_width(back), 37);
    ASSERT_EQ(cairo_image_surface_get_height(back), 23);
    // Cairo reads an RGB PNG as RGB24 and an RGBA one as ARGB32: the format round-trips.
    EXPECT_EQ(cairo_image_surface_get_format(back), format);
    int off = 0;
    for (int y = 0; y < 23; ++y)
      for (int x = 0; x < 37; ++x) {
        const std::uint32_t p = pixel(s, x, y), q = pixel(back, x, y);
        if (format == CAIRO_FORMAT_RGB24) {
          off += (p & 0xFFFFFF) != (q & 0xFFFFFF);
          continue;
        }
        // Un-premultiplying and premultiplying again loses at most one step per channel.
        EXPECT_EQ(p >> 24, q >> 24);
        for (int shift : {0, 8, 16}) {
          const int d = static_cast<int>((p >> shift) & 255) - static_cast<int>((q >> shift) & 255);
          off += d > 1 || d < -1;
        }
      }
    EXPECT_EQ(off, 0) << "format " << format;
    cairo_surface_destroy(back);
    cairo_surface_destroy(s);
  }
}

// Packing the rows in the surface's own memory must read every pixel before it is overwritten,
// at the narrowest widths too (the first row's filter byte lands on its first pixel).
TEST(SurfacePng, ConsumingTheSurfaceGivesTheSameBytes) {
  for (cairo_format_t format : {CAIRO_FORMAT_RGB24, CAIRO_FORMAT_ARGB32})
    for (int w : {1, 2, 3, 5, 37, 64})
      for (int h : {1, 2, 23}) {
        cairo_surface_t* kept = testSurface(format, w, h);
        cairo_surface_t* consumed = testSurface(format, w, h);
        EXPECT_EQ(encodeSurfacePngConsuming(consumed), encodeSurfacePng(kept))
            << "format " << format << ", " << w << " x " << h;
        cairo_surface_destroy(kept);
        cairo_surface_destroy(consumed);
      }
}

TEST(SurfacePng, RefusesOtherFormats) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_A8, 8, 8);
  EXPECT_THROW(encodeSurfacePng(s), std::runtime_error);
  EXPECT_THROW(encodeSurfacePngConsuming(s), std::runtime_error);
  cairo_surface_destroy(s);
}

}  // namespace
}  // namespace spacearm::graphics::raster
