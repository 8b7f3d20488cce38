// The box filter of supersampled rows, with a fixed path for the report's 2 x 2.
#include "graphics/render/Downsample.h"

#include <algorithm>
#include <cstdint>

namespace spacearm::graphics::render {

namespace {

// Frame rows [y0, y1) of `out`, each pixel the rounded mean of its scale x scale device pixels (a
// box filter: the supersampled frame's antialiasing); device_row(r) is device row r from the top.
template <class DeviceRow>
void downsampleRows(const DeviceRow& device_row, int scale, int y0, int y1, raster::Image& out) {
  const int w = out.width();
  if (scale == 2) {  // the report's frames: a fixed filter the compiler vectorizes
    for (int y = y0; y < y1; ++y) {
      const std::uint8_t* a = device_row(2 * y);
      const std::uint8_t* b = device_row(2 * y + 1);
      std::uint8_t* dst = out.row(y);
      for (int x = 0; x < w; ++x, a += 8, b += 8, dst += 4)
        for (int c = 0; c < 4; ++c)
          dst[c] = static_cast<std::uint8_t>((a[c] + a[c + 4] + b[c] + b[c + 4] + 2) / 4);
    }
    return;
  }
  const int n = scale * scale;
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* dst = out.row(y);
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < scale; ++dy) {
          const std::uint8_t* src = device_row(y * scale + dy) + 4 * x * scale + c;
          for (int dx = 0; dx < scale; ++dx) sum += src[4 * dx];
        }
        dst[4 * x + c] = static_cast<std::uint8_t>((sum + n / 2) / n);
      }
  }
}

}  // namespace

raster::Image readDownsampled(OffscreenContext& ctx, int scale) {
  constexpr int kBandDeviceRows = 64;  // 0.5 MB of the report's largest frame per read
  const int device_w = ctx.width(), device_h = ctx.height();
  raster::Image out(device_w / scale, device_h / scale);
  const std::size_t device_row_bytes = static_cast<std::size_t>(device_w) * 4;
  const int band = std::max(1, kBandDeviceRows / scale);  // frame rows per read
  ctx.resolve();
  for (int y0 = 0; y0 < out.height(); y0 += band) {
    const int y1 = std::min(out.height(), y0 + band);
    // Device rows [scale y0, scale y1) from the top are GL rows [first, device_h - scale y0).
    const int first = device_h - scale * y1;
    const std::uint8_t* rows = ctx.readRows(first, scale * (y1 - y0));
    const auto device_row = [&](int r) {
      return rows + (device_h - 1 - r - first) * device_row_bytes;
    };
    downsampleRows(device_row, scale, y0, y1, out);
  }
  return out;
}

}  // namespace spacearm::graphics::render
