// PNG bytes of Images: exact round trips, the colour type by opacity, the same bytes each time.
#include "graphics/raster/Png.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace spacearm::graphics::raster {
namespace {

// A gradient with flat areas, odd-sized (row strides).
Image gradient(std::uint8_t alpha) {
  Image im(37, 23);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x)
      im.set(x, y,
             Rgba8{static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                   static_cast<std::uint8_t>(x < 18 ? 40 : 200), alpha});
  return im;
}

// The IHDR colour type: 2 RGB, 6 RGBA (after the 8-byte signature, length, "IHDR", size, depth).
int colourType(const std::string& png) {
  return static_cast<unsigned char>(png.at(25));
}

TEST(Png, AnOpaqueImageIsRgbAndRoundTripsExactly) {
  const Image im = gradient(255);
  const std::string png = encodePng(im);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(colourType(png), 2);
  EXPECT_EQ(decodePng(png), im);
  EXPECT_EQ(encodePng(im), png);  // no time stamp: the same pixels, the same bytes
  Image other = im;
  other.set(5, 5, Rgba8{1, 2, 3});
  EXPECT_NE(encodePng(other), png);
}

TEST(Png, TranslucencyIsRgbaAndGoesThroughCairosPremultipliedPixels) {
  Image im(3, 1, Rgba8{0, 0, 0, 0});
  im.set(0, 0, Rgba8{200, 100, 50, 255});
  im.set(1, 0, Rgba8{200, 100, 50, 128});
  const std::string png = encodePng(im);
  EXPECT_EQ(colourType(png), 6);
  const Image back = decodePng(png);
  EXPECT_EQ(back.at(0, 0), (Rgba8{200, 100, 50, 255}));
  // Premultiplied with rounding, (c a + 127) / 255, then divided back, (p 255 + a / 2) / a:
  // 200 -> 100 -> 199, 100 -> 50 -> 100, 50 -> 25 -> 50.
  EXPECT_EQ(back.at(1, 0), (Rgba8{199, 100, 50, 128}));
  EXPECT_EQ(back.at(2, 0), (Rgba8{0, 0, 0, 0}));
}

TEST(Png, RefusesAnEmptyImageAndBytesThatAreNoPng) {
  EXPECT_THROW(encodePng(Image()), std::runtime_error);
  EXPECT_THROW(decodePng("not a png"), std::runtime_error);
  const std::string png = encodePng(gradient(255));
  EXPECT_THROW(decodePng(png.substr(0, png.size() / 2)), std::runtime_error);
}

}  // namespace
}  // namespace spacearm::graphics::raster
