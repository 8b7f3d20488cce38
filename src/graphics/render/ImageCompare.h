// Per-channel comparison of two images with a tolerance, and the difference image to inspect.
#pragma once

#include <string>

#include "graphics/raster/Image.h"

namespace spacearm::graphics::render {

struct CompareOptions {
  int tolerance = 8;              // per channel, 0..255: software rasterizers differ by a few
  double maxBadFraction = 0.002;  // share of pixels allowed beyond the tolerance (edges)
};

struct CompareResult {
  bool sizesMatch = false;
  int maxDelta = 0;    // largest per-channel difference over the image
  long badPixels = 0;  // pixels with some channel beyond the tolerance
  double badFraction = 0.0;
  bool passed = false;
  raster::Image diff;  // greyed expected image, bad pixels in red, smaller differences in amber
  std::string summary() const;
};

CompareResult compareImages(const raster::Image& expected, const raster::Image& actual,
                            const CompareOptions& options = CompareOptions());

}  // namespace spacearm::graphics::render
