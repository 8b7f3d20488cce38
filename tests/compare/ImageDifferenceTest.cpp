// The image comparison: a one-level change against the channel tolerance, sizes, the difference
// image's marks where the pixels moved.
#include "compare/ImageDifference.h"

#include <gtest/gtest.h>

namespace spacearm::compare {
namespace {

using graphics::raster::Image;
using graphics::raster::Rgba8;

Image figureLike() {
  Image im(40, 30, Rgba8{255, 255, 255, 255});
  graphics::raster::fillRect(im, 5, 5, 10, 10, Rgba8{31, 119, 180, 255});
  return im;
}

TEST(ImageDifference, OnePixelOffByOnePassesAtTwoAndFailsAtZero) {
  const Image a = figureLike();
  Image b = a;
  b.set(7, 8, Rgba8{32, 119, 180, 255});  // one channel of one pixel, one level

  const ImageTolerance loose{2, 0};
  const ImageChange at2 = imageDifference("f.png", a, b, loose);
  EXPECT_EQ(at2.max_channel_difference, 1);
  EXPECT_EQ(at2.differing_pixels, 0u);
  EXPECT_FALSE(imageMoved(at2, loose));

  const ImageTolerance exact{0, 0};
  const ImageChange at0 = imageDifference("f.png", a, b, exact);
  EXPECT_EQ(at0.differing_pixels, 1u);
  EXPECT_DOUBLE_EQ(at0.differing_share, 1.0 / (40 * 30));
  EXPECT_TRUE(imageMoved(at0, exact));
  // A share above the one pixel lets it pass; one at it does not.
  EXPECT_FALSE(imageMoved(at0, ImageTolerance{0, 2.0 / (40 * 30)}));
  EXPECT_TRUE(imageMoved(at0, ImageTolerance{0, 0.5 / (40 * 30)}));
}

TEST(ImageDifference, TheDifferenceImageMarksOnlyTheMovedPixels) {
  const Image a = figureLike();
  Image b = a;
  b.set(7, 8, Rgba8{31, 119, 181, 255});  // 1 level: within T = 2
  b.set(20, 20, Rgba8{0, 0, 0, 255});     // 255 levels: beyond
  const ImageChange c = imageDifference("f.png", a, b, ImageTolerance{2, 0});
  EXPECT_EQ(c.differing_pixels, 1u);
  EXPECT_EQ(c.max_channel_difference, 255);
  ASSERT_EQ(c.difference.width(), 40);
  ASSERT_EQ(c.difference.height(), 30);
  EXPECT_EQ(c.difference.at(20, 20), (Rgba8{255, 0, 0, 255}));   // beyond: red
  EXPECT_EQ(c.difference.at(7, 8), (Rgba8{255, 190, 90, 255}));  // within: amber
  // Unmoved pixels are grey: white stays white, the blue square a light grey.
  EXPECT_EQ(c.difference.at(0, 0), (Rgba8{255, 255, 255, 255}));
  const Rgba8 square = c.difference.at(6, 6);
  EXPECT_EQ(square.r, square.g);
  EXPECT_EQ(square.g, square.b);
  EXPECT_LT(square.r, 255);
  EXPECT_GT(square.r, 200);
}

TEST(ImageDifference, AnotherSizeMovesWithoutADifferenceImage) {
  const Image a = figureLike();
  const Image b(41, 30, Rgba8{255, 255, 255, 255});
  const ImageChange c = imageDifference("f.png", a, b, ImageTolerance{255, 1});
  EXPECT_TRUE(c.resized());
  EXPECT_TRUE(c.difference.empty());
  EXPECT_TRUE(imageMoved(c, ImageTolerance{255, 1}));
}

TEST(ImageDifference, EqualImagesDoNotMove) {
  const Image a = figureLike();
  const ImageChange c = imageDifference("f.png", a, a, ImageTolerance{});
  EXPECT_EQ(c.max_channel_difference, 0);
  EXPECT_FALSE(imageMoved(c, ImageTolerance{}));
}

}  // namespace
}  // namespace spacearm::compare
