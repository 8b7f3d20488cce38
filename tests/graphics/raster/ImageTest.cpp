// The RGBA image: its defaults and the blits, crops and fills, pixel by pixel.
#include "graphics/raster/Image.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace spacearm::graphics::raster {
namespace {

const Rgba8 kWhite{255, 255, 255, 255};
const Rgba8 kRed{255, 0, 0, 255};

TEST(Image, ColoursAreOpaqueByDefaultAndNewImagesClear) {
  EXPECT_EQ(Rgba8{}, (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ((Rgba8{10, 20, 30}), (Rgba8{10, 20, 30, 255}));
  const Image clear(3, 2);
  EXPECT_FALSE(clear.opaque());
  EXPECT_EQ(clear.bytes(), std::vector<std::uint8_t>(3 * 2 * 4, 0));
  const Image white(3, 2, kWhite);
  EXPECT_TRUE(white.opaque());
  EXPECT_EQ(white.at(2, 1), kWhite);
  EXPECT_TRUE(Image().empty());
  EXPECT_THROW(Image(-1, 2), std::invalid_argument);
  EXPECT_THROW(white.at(3, 0), std::out_of_range);
  EXPECT_THROW(white.at(0, -1), std::out_of_range);
}

TEST(Image, SetWritesTheRgbaBytesOfOnePixel) {
  Image im(4, 3);
  im.set(1, 2, Rgba8{1, 2, 3, 4});
  const std::size_t at = (2 * 4 + 1) * 4;  // row 2, column 1
  EXPECT_EQ(im.bytes()[at], 1);
  EXPECT_EQ(im.bytes()[at + 1], 2);
  EXPECT_EQ(im.bytes()[at + 2], 3);
  EXPECT_EQ(im.bytes()[at + 3], 4);
  EXPECT_EQ(im.row(2)[4], 1);
}

TEST(Image, BlitClipsToTheDestination) {
  Image dst(4, 3, kWhite);
  const Image src(2, 2, kRed);
  blit(dst, src, -1, 2);  // only its top-right pixel lands, on (0, 2)
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(dst.at(x, y), (x == 0 && y == 2) ? kRed : kWhite) << x << "," << y;
  blit(dst, src, 4, 0);  // wholly outside: nothing
  EXPECT_EQ(dst.at(3, 0), kWhite);
}

TEST(Image, CropKeepsTheRectangleInsideTheImage) {
  Image im(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      im.set(x, y, Rgba8{static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), 7, 255});
  const Image c = crop(im, 2, 1, 5, 5);
  ASSERT_EQ(c.width(), 2);
  ASSERT_EQ(c.height(), 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) EXPECT_EQ(c.at(x, y), im.at(x + 2, y + 1));
  EXPECT_TRUE(crop(im, 5, 0, 2, 2).empty());
}

TEST(Image, FillRectIsClipped) {
  Image im(3, 3, kWhite);
  fillRect(im, 1, -2, 10, 3, kRed);  // rows 0 (of -2..0), columns 1..2
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      EXPECT_EQ(im.at(x, y), (y == 0 && x >= 1) ? kRed : kWhite) << x << "," << y;
}

}  // namespace
}  // namespace spacearm::graphics::raster
