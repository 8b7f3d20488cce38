// libpng driver for Cairo image surfaces: fixed settings, written to memory.
#include "report/png/SurfacePng.h"

#include <png.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace spacearm::png {

namespace {

void appendToString(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}
void noFlush(png_structp) {}

[[noreturn]] void onError(png_structp, png_const_charp message) {
  throw std::runtime_error(std::string("libpng: ") + message);
}
void onWarning(png_structp, png_const_charp) {}

// Frees the write struct however the encoding ends.
struct WriteStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  WriteStruct() {
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
    if (!png) throw std::runtime_error("libpng: cannot create a write struct");
    info = png_create_info_struct(png);
    if (!info) {
      png_destroy_write_struct(&png, nullptr);
      throw std::runtime_error("libpng: cannot create an info struct");
    }
  }
  ~WriteStruct() { png_destroy_write_struct(&png, &info); }
  WriteStruct(const WriteStruct&) = delete;
  WriteStruct& operator=(const WriteStruct&) = delete;
};

}  // namespace

std::string encodeSurfacePng(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const cairo_format_t format = cairo_image_surface_get_format(surface);
  if (format != CAIRO_FORMAT_RGB24 && format != CAIRO_FORMAT_ARGB32)
    throw std::runtime_error("PNG: only RGB24 and ARGB32 image surfaces can be encoded");
  const bool alpha = format == CAIRO_FORMAT_ARGB32;
  const int w = cairo_image_surface_get_width(surface);
  const int h = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  if (w <= 0 || h <= 0 || !data) throw std::runtime_error("PNG: the surface is empty");

  std::string out;
  WriteStruct ws;
  png_set_write_fn(ws.png, &out, appendToString, noFlush);
  png_set_compression_level(ws.png, 6);
  png_set_filter(ws.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(ws.png, ws.info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8,
               alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(ws.png, ws.info);
  const int channels = alpha ? 4 : 3;
  std::vector<png_byte> row(static_cast<std::size_t>(w) * channels);
  for (int y = 0; y < h; ++y) {
    // Cairo keeps a pixel as a native-endian 32-bit word: A (or unused) R G B from the top.
    const auto* src =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    png_byte* dst = row.data();
    for (int x = 0; x < w; ++x, dst += channels) {
      const std::uint32_t p = src[x];
      std::uint32_t r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      if (alpha) {
        const std::uint32_t a = p >> 24;
        if (a == 0) {
          r = g = b = 0;
        } else if (a != 255) {  // un-premultiply as Cairo's writer does (rounded)
          r = (r * 255 + a / 2) / a;
          g = (g * 255 + a / 2) / a;
          b = (b * 255 + a / 2) / a;
        }
        dst[3] = static_cast<png_byte>(a);
      }
      dst[0] = static_cast<png_byte>(r);
      dst[1] = static_cast<png_byte>(g);
      dst[2] = static_cast<png_byte>(b);
    }
    png_write_row(ws.png, row.data());
  }
  png_write_end(ws.png, ws.info);
  return out;
}

}  // namespace spacearm::png
