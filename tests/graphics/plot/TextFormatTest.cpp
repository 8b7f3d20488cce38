// Number and label text: exact decimals, U+2212, sub/superscripts, units.
#include <gtest/gtest.h>

#include <cmath>

#include "graphics/plot/TextFormat.h"

namespace spacearm::graphics::plot {
namespace {

TEST(TextFormat, FormatDecimalIsExact) {
  EXPECT_EQ(formatDecimal(25, -2), "0.25");
  EXPECT_EQ(formatDecimal(-3, 0), "\u22123");
  EXPECT_EQ(formatDecimal(7, 2), "700");
  EXPECT_EQ(formatDecimal(0, -2), "0.00");
  EXPECT_EQ(formatDecimal(0, 3), "0");
  EXPECT_EQ(formatDecimal(-5, -3), "\u22120.005");
  EXPECT_EQ(formatDecimal(123456, -3), "123.456");
}

TEST(TextFormat, FormatNumberRoundsTheDecimalValue) {
  EXPECT_EQ(formatNumber(0.1 + 0.2, 2), "0.30");
  EXPECT_EQ(formatNumber(0.1 + 0.2, 0), "0");
  EXPECT_EQ(formatNumber(2.675, 2), "2.68");    // the binary value is 2.67499999...
  EXPECT_EQ(formatNumber(-0.0001, 2), "0.00");  // no "−0.00"
  EXPECT_EQ(formatNumber(-1.5, 1), "\u22121.5");
  EXPECT_EQ(formatNumber(9.999, 2), "10.00");
  EXPECT_EQ(formatNumber(1234.5, 0), "1235");
  EXPECT_EQ(formatNumber(0.0004, 3), "0.000");
  EXPECT_EQ(formatNumber(0.0005, 3), "0.001");
  EXPECT_EQ(formatNumber(1e-7, 8), "0.00000010");
}

TEST(TextFormat, UnicodeMinus) {
  EXPECT_EQ(withUnicodeMinus("-1.5"), "\u22121.5");
  EXPECT_EQ(withUnicodeMinus("1e-05"), "1e\u221205");
  EXPECT_EQ(withUnicodeMinus("a-b"), "a-b");
}

TEST(TextFormat, Scripts) {
  EXPECT_EQ(superscript(-3), "\u207B\u00B3");
  EXPECT_EQ(superscript(10), "\u00B9\u2070");
  EXPECT_EQ(subscript(2), "\u2082");
  EXPECT_EQ(subscript(13), "\u2081\u2083");
}

TEST(TextFormat, AxisLabels) {
  EXPECT_EQ(axisLabel("time", "t", "s"), "time t (s)");
  EXPECT_EQ(axisLabel("torque", "\u03C4" + subscript(2), "N m"), "torque \u03C4\u2082 (N m)");
  EXPECT_EQ(axisLabel("gain", "K_P", ""), "gain K_P");
  EXPECT_EQ(axisLabel("", "q", "rad"), "q (rad)");
  EXPECT_EQ(axisLabel("ratio", "", "1"), "ratio");
}

TEST(TextFormat, SiPrefixes) {
  // The prefix that leaves 1 to 999 before the point, at the decades' edges.
  const auto check = [](double largest, double factor, std::string_view prefix) {
    const SiPrefix si = siPrefixFor(largest, -9);
    EXPECT_EQ(si.factor, factor) << largest;
    EXPECT_EQ(si.prefix, prefix) << largest;
    EXPECT_GE(std::abs(largest) * si.factor, 1.0) << largest;
    EXPECT_LT(std::abs(largest) * si.factor, 1000.0) << largest;
  };
  check(7.4e-15, 1e15, "f");
  check(1e-12, 1e12, "p");
  check(9.99e-13, 1e15, "f");
  check(1e-6, 1e6, "\u00B5");
  check(0.5, 1e3, "m");
  check(3, 1, "");
  check(-2e-10, 1e12, "p");  // a magnitude
  // Below atto it stays atto; above the unit it stays the unit; nothing to scale: the fallback.
  EXPECT_EQ(siPrefixFor(1e-21, -9).prefix, "a");
  EXPECT_EQ(siPrefixFor(5e4, -9).factor, 1);
  EXPECT_EQ(siPrefixFor(0, -9).prefix, "n");
  EXPECT_EQ(siPrefixFor(std::nan(""), -12).prefix, "p");
}

}  // namespace
}  // namespace spacearm::graphics::plot
