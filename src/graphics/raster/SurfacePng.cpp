// The PNG container written by hand around a libdeflate-compressed image: it is small, and the
// compression is most of a figure's cost.
#include "graphics/raster/SurfacePng.h"

#include <libdeflate.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace spacearm::graphics::raster {

namespace {

void putU32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 255);
}

// A chunk: length, type, data, CRC-32 of type and data.
void putChunk(std::string& out, const char type[4], const void* data, std::size_t size) {
  putU32(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.append(type, 4);
  out.append(static_cast<const char*>(data), size);
  putU32(out, libdeflate_crc32(0, out.data() + start, size + 4));
}

// The PNG of a filtered image (each row its filter-type byte and its pixels), compressed whole.
std::string pngOfFiltered(const std::uint8_t* raw, std::size_t raw_size, int w, int h, bool alpha) {
  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor(
      libdeflate_alloc_compressor(6), libdeflate_free_compressor);
  if (!compressor) throw std::runtime_error("PNG: cannot allocate a compressor");
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), raw_size);
  // Uninitialised: only the compressed bytes are ever written, so only their pages are touched.
  const std::unique_ptr<std::uint8_t[]> idat(new std::uint8_t[bound]);
  const std::size_t idat_size =
      libdeflate_zlib_compress(compressor.get(), raw, raw_size, idat.get(), bound);
  if (idat_size == 0) throw std::runtime_error("PNG: compression failed");

  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  putU32(ihdr, static_cast<std::uint32_t>(w));
  putU32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += static_cast<char>(8);              // bit depth
  ihdr += static_cast<char>(alpha ? 6 : 2);  // colour type: RGBA or RGB
  ihdr += std::string(3, '\0');              // deflate, adaptive filtering, no interlace
  out.reserve(8 + 25 + idat_size + 12 + 12);
  putChunk(out, "IHDR", ihdr.data(), ihdr.size());
  putChunk(out, "IDAT", idat.get(), idat_size);
  putChunk(out, "IEND", nullptr, 0);
  return out;
}

struct SurfacePixels {
  bool alpha = false;
  int w = 0, h = 0, stride = 0;
  unsigned char* data = nullptr;
};

SurfacePixels pixelsOf(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const cairo_format_t format = cairo_image_surface_get_format(surface);
  if (format != CAIRO_FORMAT_RGB24 && format != CAIRO_FORMAT_ARGB32)
    throw std::runtime_error("PNG: only RGB24 and ARGB32 image surfaces can be encoded");
  SurfacePixels p;
  p.alpha = format == CAIRO_FORMAT_ARGB32;
  p.w = cairo_image_surface_get_width(surface);
  p.h = cairo_image_surface_get_height(surface);
  p.stride = cairo_image_surface_get_stride(surface);
  p.data = cairo_image_surface_get_data(surface);
  if (p.w <= 0 || p.h <= 0 || !p.data) throw std::runtime_error("PNG: the surface is empty");
  return p;
}

// Cairo keeps a pixel as a native-endian 32-bit word: A (or unused) R G B from the top.
std::uint32_t pixelAt(const unsigned char* row, int x) {
  std::uint32_t p;
  std::memcpy(&p, row + 4 * static_cast<std::size_t>(x), 4);
  return p;
}

void putRgb(std::uint8_t* dst, std::uint32_t p) {
  dst[0] = static_cast<std::uint8_t>((p >> 16) & 255);
  dst[1] = static_cast<std::uint8_t>((p >> 8) & 255);
  dst[2] = static_cast<std::uint8_t>(p & 255);
}

}  // namespace

std::string encodeSurfacePng(cairo_surface_t* surface) {
  const SurfacePixels px = pixelsOf(surface);
  const int w = px.w, h = px.h;
  // The filtered image: each row a filter-type byte (0, none) and its pixels.
  const int channels = px.alpha ? 4 : 3;
  const std::size_t row_bytes = static_cast<std::size_t>(w) * channels + 1;
  // Uninitialised (every byte is written): zeroing megabytes costs as much as compressing them.
  const std::size_t raw_size = row_bytes * h;
  const std::unique_ptr<std::uint8_t[]> raw(new std::uint8_t[raw_size]);
  for (int y = 0; y < h; ++y) {
    const unsigned char* src = px.data + static_cast<std::size_t>(y) * px.stride;
    std::uint8_t* dst = raw.get() + y * row_bytes;
    *dst++ = 0;
    for (int x = 0; x < w; ++x, dst += channels) {
      const std::uint32_t p = pixelAt(src, x);
      if (!px.alpha) {
        putRgb(dst, p);
        continue;
      }
      std::uint32_t r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      const std::uint32_t a = p >> 24;
      if (a == 0) {
        r = g = b = 0;
      } else if (a != 255) {  // un-premultiply as Cairo's writer does (rounded)
        r = (r * 255 + a / 2) / a;
        g = (g * 255 + a / 2) / a;
        b = (b * 255 + a / 2) / a;
      }
      putRgb(dst, (r << 16) | (g << 8) | b);
      dst[3] = static_cast<std::uint8_t>(a);
    }
  }
  return pngOfFiltered(raw.get(), raw_size, w, h, px.alpha);
}

std::string encodeSurfacePngConsuming(cairo_surface_t* surface) {
  const SurfacePixels px = pixelsOf(surface);
  if (px.alpha) return encodeSurfacePng(surface);
  const int w = px.w, h = px.h;
  const std::size_t row_bytes = static_cast<std::size_t>(w) * 3 + 1;
  // Row y's packed bytes start at y (3w + 1), never after its pixels' start y * stride (stride
  // >= 4w), and pixel x's three bytes end before pixel x + 1 begins: read before overwritten.
  for (int y = 0; y < h; ++y) {
    const unsigned char* src = px.data + static_cast<std::size_t>(y) * px.stride;
    std::uint8_t* dst = px.data + y * row_bytes;
    const std::uint32_t first = pixelAt(src, 0);  // the filter byte may land on it
    *dst++ = 0;
    putRgb(dst, first);
    dst += 3;
    for (int x = 1; x < w; ++x, dst += 3) putRgb(dst, pixelAt(src, x));
  }
  cairo_surface_mark_dirty(surface);
  return pngOfFiltered(px.data, row_bytes * h, w, h, false);
}

}  // namespace spacearm::graphics::raster
