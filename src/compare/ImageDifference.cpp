// Per-pixel difference with a tolerance, and the amplified difference image.
#include "compare/ImageDifference.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "compare/CompareError.h"
#include "graphics/raster/Png.h"

namespace spacearm::compare {

namespace {

constexpr graphics::raster::Rgba8 kWithinTolerance{255, 190, 90, 255};

// Faded grey of the baseline pixel: the figure stays recognisable under the marks.
graphics::raster::Rgba8 faded(const std::uint8_t* p) {
  const int luma = (p[0] * 54 + p[1] * 183 + p[2] * 19) / 256;
  const int a = p[3];
  const int grey = 255 - (255 - luma) * a / 255 / 5;
  const auto g = static_cast<std::uint8_t>(grey);
  return {g, g, g, 255};
}

// Beyond the tolerance: from pink (a small difference) to pure red (32 levels and more).
graphics::raster::Rgba8 beyond(int d) {
  const auto gb = static_cast<std::uint8_t>(std::max(0, 128 - 4 * d));
  return {255, gb, gb, 255};
}

std::uint32_t bigEndian(std::string_view b, std::size_t at) {
  return std::uint32_t(static_cast<unsigned char>(b[at])) << 24 |
         std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16 |
         std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8 |
         std::uint32_t(static_cast<unsigned char>(b[at + 3]));
}

}  // namespace

PngSize checkedPngSize(std::string_view png, const std::string& file) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  // Signature (8), IHDR's length (4, always 13) and type (4), width (4), height (4).
  if (png.size() < 24 || std::memcmp(png.data(), kSignature, 8) != 0)
    throw CompareError(file + ": not a PNG (no PNG signature)");
  if (bigEndian(png, 8) != 13 || png.substr(12, 4) != "IHDR")
    throw CompareError(file + ": not a PNG spacearm can read (no IHDR chunk first)");
  const PngSize size{bigEndian(png, 16), bigEndian(png, 20)};
  const std::string wxh = std::to_string(size.width) + " x " + std::to_string(size.height);
  if (size.width == 0 || size.height == 0)
    throw CompareError(file + ": a PNG of " + wxh + " pixels (empty)");
  if (size.width > kMaxPngSide || size.height > kMaxPngSide ||
      std::uint64_t{size.width} * size.height > kMaxPngPixels)
    throw CompareError(file + ": a PNG of " + wxh + " pixels, over the " +
                       std::to_string(kMaxPngSide) + " pixels a side and " +
                       std::to_string(kMaxPngPixels >> 20) +
                       " Mpixel in all that compare decodes; not a figure spacearm wrote");
  return size;
}

graphics::raster::Image decodeComparedPng(std::string_view png, const std::string& file) {
  checkedPngSize(png, file);
  try {
    return graphics::raster::decodePng(png);
  } catch (const std::runtime_error& e) {
    throw CompareError(file + ": not a PNG spacearm can read: " + e.what());
  }
}

ImageChange imageDifference(const std::string& path, const graphics::raster::Image& baseline,
                            const graphics::raster::Image& changed,
                            const ImageTolerance& tolerance) {
  ImageChange c;
  c.path = path;
  c.baseline_width = baseline.width();
  c.baseline_height = baseline.height();
  c.changed_width = changed.width();
  c.changed_height = changed.height();
  if (c.resized()) return c;
  c.difference = graphics::raster::Image(baseline.width(), baseline.height());
  for (int y = 0; y < baseline.height(); ++y) {
    const std::uint8_t* a = baseline.row(y);
    const std::uint8_t* b = changed.row(y);
    std::uint8_t* out = c.difference.row(y);
    for (int x = 0; x < baseline.width(); ++x, a += 4, b += 4, out += 4) {
      int d = 0;
      for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
      c.max_channel_difference = std::max(c.max_channel_difference, d);
      if (d > tolerance.max_channel) ++c.differing_pixels;
      const graphics::raster::Rgba8 p = d == 0                       ? faded(a)
                                        : d <= tolerance.max_channel ? kWithinTolerance
                                                                     : beyond(d);
      out[0] = p.r;
      out[1] = p.g;
      out[2] = p.b;
      out[3] = p.a;
    }
  }
  const double pixels = double(baseline.width()) * baseline.height();
  c.differing_share = pixels > 0 ? double(c.differing_pixels) / pixels : 0;
  return c;
}

bool imageMoved(const ImageChange& change, const ImageTolerance& tolerance) {
  return change.resized() ||
         (change.differing_pixels > 0 && change.differing_share > tolerance.share);
}

}  // namespace spacearm::compare
