// An 8-bit RGBA pixel buffer, top row first, and the blits that compose frames from it.
#pragma once

#include <cstdint>
#include <vector>

namespace spacearm::graphics::raster {

// Straight (not premultiplied) alpha; opaque unless said otherwise.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba8& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Rgba8& o) const { return !(*this == o); }
};

inline constexpr Rgba8 kTransparent{0, 0, 0, 0};

class Image {
 public:
  Image() = default;
  // Throws std::invalid_argument for a negative size.
  Image(int width, int height, Rgba8 fill = kTransparent);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  // Pixel (x, y), x to the right, y down from the top-left corner; std::out_of_range outside.
  Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 c);

  std::uint8_t* row(int y) { return data_.data() + static_cast<std::size_t>(y) * width_ * 4; }
  const std::uint8_t* row(int y) const {
    return data_.data() + static_cast<std::size_t>(y) * width_ * 4;
  }
  std::vector<std::uint8_t>& bytes() { return data_; }
  const std::vector<std::uint8_t>& bytes() const { return data_; }

  // True when every alpha is 255.
  bool opaque() const;

  bool operator==(const Image& o) const {
    return width_ == o.width_ && height_ == o.height_ && data_ == o.data_;
  }
  bool operator!=(const Image& o) const { return !(*this == o); }

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> data_;
};

// Copies src into dst with its top-left corner at (x, y), clipped to dst (no blending).
void blit(Image& dst, const Image& src, int x, int y);

// The rectangle [x, x+w) x [y, y+h) of src, clipped to it.
Image crop(const Image& src, int x, int y, int w, int h);

// Fills a rectangle (clipped) with a colour.
void fillRect(Image& dst, int x, int y, int w, int h, Rgba8 c);

}  // namespace spacearm::graphics::raster
