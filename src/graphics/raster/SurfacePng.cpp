// The PNG container written by hand around a libdeflate-compressed image: it is small, and the
// compression is most of a figure's cost.
#include "graphics/raster/SurfacePng.h"

#include <libdeflate.h>

#include <cstdint>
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

  // The filtered image: each row a filter-type byte (0, none) and its pixels.
  const int channels = alpha ? 4 : 3;
  const std::size_t row_bytes = static_cast<std::size_t>(w) * channels + 1;
  // Uninitialised (every byte is written): zeroing megabytes costs as much as compressing them.
  const std::size_t raw_size = row_bytes * h;
  const std::unique_ptr<std::uint8_t[]> raw(new std::uint8_t[raw_size]);
  for (int y = 0; y < h; ++y) {
    // Cairo keeps a pixel as a native-endian 32-bit word: A (or unused) R G B from the top.
    const auto* src =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    std::uint8_t* dst = raw.get() + y * row_bytes;
    *dst++ = 0;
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
        dst[3] = static_cast<std::uint8_t>(a);
      }
      dst[0] = static_cast<std::uint8_t>(r);
      dst[1] = static_cast<std::uint8_t>(g);
      dst[2] = static_cast<std::uint8_t>(b);
    }
  }

  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor(
      libdeflate_alloc_compressor(6), libdeflate_free_compressor);
  if (!compressor) throw std::runtime_error("PNG: cannot allocate a compressor");
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), raw_size);
  const std::unique_ptr<std::uint8_t[]> idat(new std::uint8_t[bound]);
  const std::size_t idat_size =
      libdeflate_zlib_compress(compressor.get(), raw.get(), raw_size, idat.get(), bound);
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

}  // namespace spacearm::graphics::raster
