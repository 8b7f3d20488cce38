// PNG through the shared writer of report/raster/ (hand-written around libdeflate) and Cairo's
// reader; file helpers.
#include "report/render/ImageIo.h"

#include <cairo.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "report/raster/SurfacePng.h"
#include "report/render/CairoImage.h"
#include "report/render/RenderError.h"

namespace spacearm::render {

namespace {

struct ReadCursor {
  const std::vector<std::uint8_t>* bytes;
  std::size_t pos;
};

cairo_status_t readBytes(void* closure, unsigned char* data, unsigned int length) {
  auto* c = static_cast<ReadCursor*>(closure);
  if (c->pos + length > c->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, c->bytes->data() + c->pos, length);
  c->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image) {
  if (image.empty()) throw RenderError("encodePng: the image is empty");
  cairo_surface_t* s = detail::toCairoSurface(image);
  std::string png;
  try {
    png = raster::encodeSurfacePng(s);
  } catch (const std::exception& e) {
    cairo_surface_destroy(s);
    throw RenderError(std::string("PNG encoding failed: ") + e.what());
  }
  cairo_surface_destroy(s);
  return std::vector<std::uint8_t>(png.begin(), png.end());
}

void writePng(const std::string& path, const Image& image) {
  writeFile(path, encodePng(image));
}

Image decodePng(const std::vector<std::uint8_t>& bytes) {
  ReadCursor cursor{&bytes, 0};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(readBytes, &cursor);
  const cairo_status_t st = cairo_surface_status(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw RenderError(std::string("Cairo: PNG decoding failed: ") + cairo_status_to_string(st));
  }
  Image out = detail::fromCairoSurface(s);
  cairo_surface_destroy(s);
  return out;
}

Image readPng(const std::string& path) {
  try {
    return decodePng(readFile(path));
  } catch (const RenderError& e) {
    throw RenderError(path + ": " + e.what());
  }
}

void writeFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw RenderError("cannot open " + path + " for writing");
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw RenderError("cannot write " + path);
}

std::vector<std::uint8_t> readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw RenderError("cannot open " + path + " for reading");
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f),
                                   std::istreambuf_iterator<char>());
}

}  // namespace spacearm::render
