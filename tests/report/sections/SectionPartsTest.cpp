// Numbers as the pages' tables show them.
#include "report/sections/SectionParts.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spacearm::report {
namespace {

TEST(ShortNumber, FourSignificantDigitsPlainInTheReadableRange) {
  EXPECT_EQ(shortNumber(0.012345678), "0.01235");
  EXPECT_EQ(shortNumber(12.3456), "12.35");
  EXPECT_EQ(shortNumber(1234.56), "1235");
  EXPECT_EQ(shortNumber(0.001), "0.001");
  EXPECT_EQ(shortNumber(45.3), "45.3");
  EXPECT_EQ(shortNumber(123456.7), "123457");
  EXPECT_EQ(shortNumber(9999.7), "10000");
  EXPECT_EQ(shortNumber(0), "0");
  EXPECT_EQ(shortNumber(-0.25), "\u22120.25");
}

TEST(ShortNumber, SmallValuesAsPowersOfTen) {
  EXPECT_EQ(shortNumber(1.234e-5), "1.23 \u00d7 10\u207b\u2075");
  EXPECT_EQ(shortNumber(-2.5e-7), "\u22122.50 \u00d7 10\u207b\u2077");
  // The mantissa rounds up into the next decade: 1.00 x 10^-4, not 10.00 x 10^-5.
  EXPECT_EQ(shortNumber(9.9996e-5), "1.00 \u00d7 10\u207b\u2074");
  EXPECT_EQ(shortNumber(NAN), "\u2014");
}

}  // namespace
}  // namespace spacearm::report
