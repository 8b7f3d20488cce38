// significantDigits: printf's %g rounding to the asked number of significant digits.
#include "base/SignificantDigits.h"

#include <gtest/gtest.h>

#include <limits>

using spacearm::base::significantDigits;

TEST(SignificantDigits, RoundsToThreeByDefault) {
  EXPECT_EQ(significantDigits(0.012345), "0.0123");
  EXPECT_EQ(significantDigits(2.0), "2");
  EXPECT_EQ(significantDigits(-1.2349), "-1.23");
  EXPECT_EQ(significantDigits(1234.5), "1.23e+03");
  EXPECT_EQ(significantDigits(0.0), "0");
}

TEST(SignificantDigits, SixDigitsAreGsText) {
  EXPECT_EQ(significantDigits(3.14159265, 6), "3.14159");
  EXPECT_EQ(significantDigits(200, 6), "200");
  EXPECT_EQ(significantDigits(std::numeric_limits<double>::infinity()), "inf");
}
