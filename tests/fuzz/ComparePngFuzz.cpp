// libFuzzer target: compare's PNG reading on arbitrary bytes: the IHDR bounds, then Cairo's decode
// and the difference of the image with itself (docs/sanitizers.md). Cairo is Debian's build (not
// instrumented): this watches what our code does with what it returns.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "compare/CompareError.h"
#include "compare/ImageDifference.h"

namespace cmp = spacearm::compare;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view png(reinterpret_cast<const char*>(data), size);
  try {
    const cmp::PngSize header = cmp::checkedPngSize(png, "fig.png");
    const spacearm::graphics::raster::Image image = cmp::decodeComparedPng(png, "fig.png");
    if (image.width() != static_cast<int>(header.width) ||
        image.height() != static_cast<int>(header.height))
      __builtin_trap();
    const cmp::ImageChange c = cmp::imageDifference("fig.png", image, image, {});
    if (cmp::imageMoved(c, {})) __builtin_trap();
  } catch (const cmp::CompareError&) {
  }
  return 0;
}
