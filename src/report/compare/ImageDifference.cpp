// Per-pixel difference with a tolerance, and the amplified difference image.
#include "report/compare/ImageDifference.h"

#include <algorithm>
#include <cstdlib>

namespace spacearm::report::compare {

namespace {

constexpr raster::Rgba8 kWithinTolerance{255, 190, 90, 255};

// Faded grey of the baseline pixel: the figure stays recognisable under the marks.
raster::Rgba8 faded(const std::uint8_t* p) {
  const int luma = (p[0] * 54 + p[1] * 183 + p[2] * 19) / 256;
  const int a = p[3];
  const int grey = 255 - (255 - luma) * a / 255 / 5;
  const auto g = static_cast<std::uint8_t>(grey);
  return {g, g, g, 255};
}

// Beyond the tolerance: from pink (a small difference) to pure red (32 levels and more).
raster::Rgba8 beyond(int d) {
  const auto gb = static_cast<std::uint8_t>(std::max(0, 128 - 4 * d));
  return {255, gb, gb, 255};
}

}  // namespace

ImageChange imageDifference(const std::string& path, const raster::Image& baseline,
                            const raster::Image& changed, const ImageTolerance& tolerance) {
  ImageChange c;
  c.path = path;
  c.baseline_width = baseline.width();
  c.baseline_height = baseline.height();
  c.changed_width = changed.width();
  c.changed_height = changed.height();
  if (c.resized()) return c;
  c.difference = raster::Image(baseline.width(), baseline.height());
  for (int y = 0; y < baseline.height(); ++y) {
    const std::uint8_t* a = baseline.row(y);
    const std::uint8_t* b = changed.row(y);
    std::uint8_t* out = c.difference.row(y);
    for (int x = 0; x < baseline.width(); ++x, a += 4, b += 4, out += 4) {
      int d = 0;
      for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
      c.max_channel_difference = std::max(c.max_channel_difference, d);
      if (d > tolerance.max_channel) ++c.differing_pixels;
      const raster::Rgba8 p = d == 0                       ? faded(a)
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

}  // namespace spacearm::report::compare
