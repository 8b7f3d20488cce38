// UTF-8 repair: valid text kept, each invalid byte one U+FFFD.
#include "graphics/raster/Utf8.h"

#include <gtest/gtest.h>

namespace spacearm::graphics::raster {
namespace {

TEST(Utf8, SanitizeReplacesEachInvalidByte) {
  EXPECT_EQ(sanitizeUtf8("caf\xC3\xA9 \xCF\x84"), "caf\xC3\xA9 \xCF\x84");
  EXPECT_EQ(sanitizeUtf8("a\xFFz"), "a\uFFFDz");
  EXPECT_EQ(sanitizeUtf8("\xC0\xAF"), "\uFFFD\uFFFD");            // overlong '/'
  EXPECT_EQ(sanitizeUtf8("\xED\xA0\x80"), "\uFFFD\uFFFD\uFFFD");  // a surrogate
  EXPECT_EQ(sanitizeUtf8("x\ny"), "x\uFFFDy");
  EXPECT_EQ(sanitizeUtf8("\xE2\x88"), "\uFFFD\uFFFD");  // cut short
}

}  // namespace
}  // namespace spacearm::graphics::raster
