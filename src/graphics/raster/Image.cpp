// RGBA pixel buffer and rectangle blits.
#include "graphics/raster/Image.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace spacearm::graphics::raster {

Image::Image(int width, int height, Rgba8 fill) : width_(width), height_(height) {
  if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
  data_.resize(static_cast<std::size_t>(width) * height * 4);  // zeros
  if (fill == kTransparent) return;
  for (std::size_t i = 0; i < data_.size(); i += 4) {
    data_[i] = fill.r;
    data_[i + 1] = fill.g;
    data_[i + 2] = fill.b;
    data_[i + 3] = fill.a;
  }
}

Rgba8 Image::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) throw std::out_of_range("Image::at");
  const std::uint8_t* p = row(y) + 4 * x;
  return Rgba8{p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba8 c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) throw std::out_of_range("Image::set");
  std::uint8_t* p = row(y) + 4 * x;
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

bool Image::opaque() const {
  for (std::size_t i = 3; i < data_.size(); i += 4) {
    if (data_[i] != 255) return false;
  }
  return true;
}

void blit(Image& dst, const Image& src, int x, int y) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(dst.width(), x + src.width());
  const int y1 = std::min(dst.height(), y + src.height());
  if (x1 <= x0 || y1 <= y0) return;
  for (int yy = y0; yy < y1; ++yy) {
    std::memcpy(dst.row(yy) + 4 * x0, src.row(yy - y) + 4 * (x0 - x),
                static_cast<std::size_t>(x1 - x0) * 4);
  }
}

Image crop(const Image& src, int x, int y, int w, int h) {
  const int x0 = std::clamp(x, 0, src.width()), y0 = std::clamp(y, 0, src.height());
  const int x1 = std::clamp(x + w, 0, src.width()), y1 = std::clamp(y + h, 0, src.height());
  Image out(std::max(0, x1 - x0), std::max(0, y1 - y0));
  blit(out, src, -x0, -y0);
  return out;
}

void fillRect(Image& dst, int x, int y, int w, int h, Rgba8 c) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(dst.width(), x + w), y1 = std::min(dst.height(), y + h);
  for (int yy = y0; yy < y1; ++yy) {
    std::uint8_t* p = dst.row(yy);
    for (int xx = x0; xx < x1; ++xx) {
      p[4 * xx] = c.r;
      p[4 * xx + 1] = c.g;
      p[4 * xx + 2] = c.b;
      p[4 * xx + 3] = c.a;
    }
  }
}

}  // namespace spacearm::graphics::raster
