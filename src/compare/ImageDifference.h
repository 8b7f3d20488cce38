// Two images pixel by pixel: how many pixels differ beyond a channel tolerance, and a difference
// image that shows where (amplified, so that a one-level change is visible).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "compare/Comparison.h"
#include "compare/Tolerances.h"
#include "graphics/raster/Image.h"

namespace spacearm::compare {

// The largest PNG compare decodes: each side at most 16384 pixels (twice the widest figure or
// filmstrip a report holds at its density) and at most 32 Mpixel in all, 128 MiB as RGBA; a
// comparison holds about five such buffers at once (two decodes, two images, the difference).
inline constexpr std::uint32_t kMaxPngSide = 16384;
inline constexpr std::uint64_t kMaxPngPixels = std::uint64_t{32} << 20;

struct PngSize {
  std::uint32_t width = 0, height = 0;
};

// The size in a PNG's IHDR chunk, read before anything is decoded. Throws CompareError
// "FILE: ..." when the bytes do not start with a PNG signature and an IHDR chunk, or the size is
// zero or over the bounds above.
PngSize checkedPngSize(std::string_view png, const std::string& file);

// checkedPngSize, then the decode (Cairo); CompareError naming the file when either fails.
graphics::raster::Image decodeComparedPng(std::string_view png, const std::string& file);

// The difference of `changed` from `baseline`. Where the sizes differ only the sizes are set.
// The difference image is the baseline in faded grey, pixels that moved within the tolerance in
// amber and those beyond it in red, the redder the larger the difference.
ImageChange imageDifference(const std::string& path, const graphics::raster::Image& baseline,
                            const graphics::raster::Image& changed,
                            const ImageTolerance& tolerance);

// A resized image, or more differing pixels than the tolerance's share.
bool imageMoved(const ImageChange& change, const ImageTolerance& tolerance);

}  // namespace spacearm::compare
