// Tolerant image comparison producing a difference image.
#include "graphics/render/ImageCompare.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace spacearm::graphics::render {

std::string CompareResult::summary() const {
  std::ostringstream s;
  if (!sizesMatch) return "image sizes differ";
  s << badPixels << " pixels (" << badFraction * 100 << "%) beyond tolerance, max channel delta "
    << maxDelta;
  return s.str();
}

CompareResult compareImages(const raster::Image& expected, const raster::Image& actual,
                            const CompareOptions& options) {
  CompareResult r;
  r.sizesMatch = expected.width() == actual.width() && expected.height() == actual.height();
  if (!r.sizesMatch) {
    r.passed = false;
    r.badPixels = static_cast<long>(std::max(expected.width(), actual.width())) *
                  std::max(expected.height(), actual.height());
    r.badFraction = 1.0;
    r.diff =
        raster::Image(std::max(expected.width(), actual.width()),
                      std::max(expected.height(), actual.height()), raster::Rgba8{255, 0, 0, 255});
    return r;
  }
  const int w = expected.width(), h = expected.height();
  r.diff = raster::Image(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* e = expected.row(y);
    const std::uint8_t* a = actual.row(y);
    std::uint8_t* d = r.diff.row(y);
    for (int x = 0; x < w; ++x) {
      int delta = 0;
      for (int c = 0; c < 4; ++c) delta = std::max(delta, std::abs(e[4 * x + c] - a[4 * x + c]));
      r.maxDelta = std::max(r.maxDelta, delta);
      const int grey = (e[4 * x] * 3 + e[4 * x + 1] * 6 + e[4 * x + 2]) / 10;
      const auto faint = static_cast<std::uint8_t>(170 + grey / 3);
      if (delta > options.tolerance) {
        ++r.badPixels;
        d[4 * x] = 230;
        d[4 * x + 1] = 0;
        d[4 * x + 2] = 0;
      } else if (delta > 0) {
        d[4 * x] = 245;
        d[4 * x + 1] = static_cast<std::uint8_t>(200 - std::min(200, delta * 12));
        d[4 * x + 2] = 60;
      } else {
        d[4 * x] = d[4 * x + 1] = d[4 * x + 2] = faint;
      }
      d[4 * x + 3] = 255;
    }
  }
  r.badFraction = static_cast<double>(r.badPixels) / (static_cast<double>(w) * h);
  r.passed = r.badFraction <= options.maxBadFraction;
  return r;
}

}  // namespace spacearm::graphics::render
