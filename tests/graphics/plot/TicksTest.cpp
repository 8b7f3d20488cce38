// Extended Wilkinson ticks against published and hand-derived results, and a brute-force search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "graphics/plot/Ticks.h"

namespace spacearm::graphics::plot {
namespace {

using V = std::vector<double>;
using S = std::vector<std::string>;

void expectValues(const TickSet& t, const V& expected) {
  ASSERT_EQ(t.values.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(t.values[i], expected[i]) << "tick " << i;  // exact: nearest doubles
}

// R labeling's documented example (labeling-package.Rd, checked output in labeling-Ex.Rout):
//   extended(8.1, 14.1, 4)  # 8 10 12 14
TEST(ExtendedTicks, RLabelingDocumentedExample) {
  expectValues(extendedTicks(8.1, 14.1, 4), {8, 10, 12, 14});
}

// [0, 1], m = 5. By hand with R's score terms (w = .25 .2 .5 .05, legibility 1):
//   0 .25 .5 .75 1 (q = 2.5): s = 1 - 3/5 - 1 + 1 = .4, c = 1, d = 1      -> .85
//   0 .2 ... 1     (q = 2)  : s = .6, c = 1, d = 2 - 5/4 = .75             -> .775
//   0 .5 1         (q = 5)  : s = .8, c = 1, d = 2 - 2 = 0                 -> .45
// so the quarters, which is also ggplot2's (scales::extended_breaks) familiar [0, 1] axis.
TEST(ExtendedTicks, UnitIntervalGivesQuarters) {
  const TickSet t = extendedTicks(0.0, 1.0, 5);
  expectValues(t, {0, 0.25, 0.5, 0.75, 1});
  EXPECT_NEAR(t.score, 0.85, 1e-12);
  EXPECT_EQ(labelTicks(t).labels, (S{"0.00", "0.25", "0.50", "0.75", "1.00"}));
}

// [1, 10], m = 5. By hand:
//   0 2.5 5 7.5 10: s = .4 (zero in), c = 1 - .5 (1^2)/.81 = .383, d = 1  -> .727
//   0 2 ... 10    : s = .6, c = .383, d = 2 - .5/.4 = .75                 -> .652
//   2 4 6 8 10    : s = -.4, c = .383, d = 2 - .5/.444 = .875             -> .464
// (ggplot2 shows 2.5 5.0 7.5 10.0 on such data: the same ticks less 0, outside its limits.)
TEST(ExtendedTicks, OneToTenGivesStepTwoAndAHalf) {
  const TickSet t = extendedTicks(1.0, 10.0, 5);
  expectValues(t, {0, 2.5, 5, 7.5, 10});
  EXPECT_NEAR(t.score, 0.25 * 0.4 + 0.2 * (1 - 0.5 / 0.81) + 0.5 + 0.05, 1e-12);
  EXPECT_EQ(labelTicks(t).labels, (S{"0.0", "2.5", "5.0", "7.5", "10.0"}));
}

// [-0.1, 1.1], m = 5. By hand: coverage of [0, 1] is 1 - .5 (.01 + .01)/.0144 = .306;
//   quarters: s = .4, d = 2 - 4/3.33 = .8   -> .611
//   fifths  : s = .6, d = 2 - 5/3.33 = .5   -> .511
//   halves  : s = .8, d = 2 - 3.33/2 = .333 -> .478
//   tenths from -0.1 to 1.1 (full coverage): s = 1, d = 2 - 10/3.33 = -1 -> 0
TEST(ExtendedTicks, SlightlyWiderThanUnit) {
  expectValues(extendedTicks(-0.1, 1.1, 5), {0, 0.25, 0.5, 0.75, 1});
}

// [-1, 1], m = 5: halves score .2 + .2 + .5 + .05 = .95 (s = .8, c = 1, d = 1); whole numbers
// -1 0 1 score .25 + .2 + 0 + .05 = .5.
TEST(ExtendedTicks, SymmetricRangeAndMinusSign) {
  const TickSet t = extendedTicks(-1.0, 1.0, 5);
  expectValues(t, {-1, -0.5, 0, 0.5, 1});
  EXPECT_EQ(labelTicks(t).labels, (S{"\u22121.0", "\u22120.5", "0.0", "0.5", "1.0"}));
}

// [0, 0.3], m = 4: 0 .1 .2 .3 has every term at its maximum (score 1, the best possible), and
// the value 0.3 is the double nearest to 3/10, not 3 * 0.1 = 0.30000000000000004.
TEST(ExtendedTicks, DecimalValuesAreNearestDoubles) {
  const TickSet t = extendedTicks(0.0, 0.3, 4);
  expectValues(t, {0.0, 0.1, 0.2, 0.3});
  EXPECT_NE(t.values[3], 3 * 0.1);
  EXPECT_NEAR(t.score, 1.0, 1e-12);
  EXPECT_EQ(labelTicks(t).labels, (S{"0.0", "0.1", "0.2", "0.3"}));
}

TEST(ExtendedTicks, SmallValuesGetACommonPowerOfTen) {
  // [0, 0.001] is [0, 1] scaled by a power of ten (every term is scale-free): quarters
  // 0 .00025 ... .001, which need five decimals -> written as 0.00 ... 1.00 x 10^-3.
  const TickSet t = extendedTicks(0.0, 0.001, 5);
  expectValues(t, {0.0, 0.00025, 0.0005, 0.00075, 0.001});
  const TickLabels l = labelTicks(t);
  EXPECT_EQ(l.scale_exp, -3);
  EXPECT_EQ(l.labels, (S{"0.00", "0.25", "0.50", "0.75", "1.00"}));
  EXPECT_EQ(scaleSuffix(-3), "\u00D710\u207B\u00B3");
  // [0, 0.003] is not: its quarters would need the base 7.5, not in Q. Thousandths score
  // .25 (s = 1) + .2 (c = 1) + .5 (2 - 4/3) + .05 = .833, halves of thousandths .7, so
  // 0 .001 .002 .003, three decimals, no common factor.
  const TickSet u = extendedTicks(0.0, 0.003, 5);
  expectValues(u, {0.0, 0.001, 0.002, 0.003});
  EXPECT_NEAR(u.score, 0.25 + 0.2 + 0.5 * (2.0 - 4.0 / 3.0) + 0.05, 1e-12);
  EXPECT_EQ(labelTicks(u).scale_exp, 0);
  EXPECT_EQ(labelTicks(u).labels, (S{"0.000", "0.001", "0.002", "0.003"}));
}

// Rounding-level data (a joint error of 1e-14 rad on an exact model) is labelled as its range
// scaled up would be: the same mantissas, 14 decades down. A range of 2e-14 was once taken for
// a single value (an absolute epsilon) and got three unrounded labels.
TEST(ExtendedTicks, RoundingLevelRangesAreScaleFree) {
  const TickSet big = extendedTicks(-1.04, 0.956, 5);
  const TickSet tiny = extendedTicks(-1.04e-14, 9.56e-15, 5);
  ASSERT_TRUE(big.exact && tiny.exact);
  EXPECT_EQ(tiny.mantissas, big.mantissas);
  EXPECT_EQ(tiny.exp10, big.exp10 - 14);
  EXPECT_EQ(labelTicks(tiny).labels, labelTicks(big).labels);
  // A true single value, and a span at the last bits of its magnitude, stay degenerate.
  EXPECT_FALSE(extendedTicks(3.0, 3.0, 5).exact);
  EXPECT_FALSE(extendedTicks(0.0, 0.0, 5).exact);
  EXPECT_FALSE(extendedTicks(1e6, 1e6 * (1 + 1e-15), 5).exact);
}

TEST(ExtendedTicks, LargeValuesGetACommonPowerOfTen) {
  const TickSet t = extendedTicks(0.0, 2.0e5, 5);
  expectValues(t, {0.0, 5.0e4, 1.0e5, 1.5e5, 2.0e5});
  const TickLabels l = labelTicks(t);
  EXPECT_EQ(l.scale_exp, 5);
  EXPECT_EQ(l.labels, (S{"0.0", "0.5", "1.0", "1.5", "2.0"}));
  // Up to 5 digits are written out.
  EXPECT_EQ(labelTicks(extendedTicks(0.0, 100.0, 5)).labels, (S{"0", "25", "50", "75", "100"}));
}

TEST(ExtendedTicks, WithinKeepsTheExactForm) {
  const TickSet t = extendedTicks(1.0, 10.0, 5).within(0.55, 10.45);
  expectValues(t, {2.5, 5, 7.5, 10});
  EXPECT_EQ(labelTicks(t).labels, (S{"2.5", "5.0", "7.5", "10.0"}));
}

TEST(ExtendedTicks, RejectsBadInput) {
  EXPECT_THROW(extendedTicks(0, 1, 1), std::invalid_argument);
  EXPECT_THROW(extendedTicks(0, std::numeric_limits<double>::infinity(), 5), std::invalid_argument);
  EXPECT_THROW(extendedTicks(std::nan(""), 1, 5), std::invalid_argument);
}

TEST(ExtendedTicks, ReversedRangeIsSwapped) {
  expectValues(extendedTicks(14.1, 8.1, 4), {8, 10, 12, 14});
}

// --- The pruned search finds the optimum of an exhaustive one. The score terms are written
// again here from the paper (Talbot et al. 2010, Sect. 4), independently of the library's.
struct Brute {
  double score = -1e300;
  double lmin = 0, lmax = 0, lstep = 0;
};

double fmodFloor(double a, double b) {
  return a - b * std::floor(a / b);
}

Brute bruteForce(double dmin, double dmax, int m) {
  const double Q[] = {1, 5, 2, 2.5, 4, 3};
  const double eps = std::numeric_limits<double>::epsilon() * 100;
  Brute best;
  const double range = dmax - dmin;
  const int zc = static_cast<int>(std::floor(std::log10(range)));
  for (int j = 1; j <= 6; ++j)
    for (int qi = 0; qi < 6; ++qi)
      for (int k = 2; k <= 4 * m + 4; ++k)
        for (int z = zc - 4; z <= zc + 2; ++z) {
          const double step = j * Q[qi] * std::pow(10.0, z);
          const double s0 = std::floor(dmax / step) * j - (k - 1) * j;
          const double s1 = std::ceil(dmin / step) * j;
          for (double start = s0; start <= s1; start += 1) {
            const double lmin = start * (step / j), lmax = lmin + step * (k - 1);
            const bool zero =
                (fmodFloor(lmin, step) < eps * step || step - fmodFloor(lmin, step) < eps * step) &&
                lmin <= 0 && lmax >= 0;
            const double simp = 1 - qi / 5.0 - j + (zero ? 1 : 0);
            const double cov = 1 - 0.5 * (std::pow(dmax - lmax, 2) + std::pow(dmin - lmin, 2)) /
                                       std::pow(0.1 * range, 2);
            const double r = (k - 1) / (lmax - lmin);
            const double rt = (m - 1) / (std::max(lmax, dmax) - std::min(dmin, lmin));
            const double dens = 2 - std::max(r / rt, rt / r);
            const double score = 0.25 * simp + 0.2 * cov + 0.5 * dens + 0.05;
            if (score > best.score) best = {score, lmin, lmax, step};
          }
        }
  return best;
}

TEST(ExtendedTicks, PrunedSearchMatchesExhaustiveSearch) {
  std::uint64_t state = 0x2545F4914F6CDD1DULL;  // fixed seed, xorshift
  const auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state % 1000000) / 1000000.0;
  };
  for (int trial = 0; trial < 150; ++trial) {
    const double scale = std::pow(10.0, std::floor(next() * 8) - 4);
    const double a = (next() * 20 - 10) * scale;
    const double b = a + (0.01 + next() * 10) * scale;
    const int m = 2 + static_cast<int>(next() * 8);
    const TickSet t = extendedTicks(a, b, m);
    const Brute ref = bruteForce(a, b, m);
    SCOPED_TRACE("range [" + std::to_string(a) + ", " + std::to_string(b) +
                 "], m = " + std::to_string(m));
    EXPECT_NEAR(t.score, ref.score, 1e-9);
    EXPECT_NEAR(t.lmin, ref.lmin, 1e-9 * (b - a));
    EXPECT_NEAR(t.lstep, ref.lstep, 1e-9 * (b - a));
  }
}

// Labels of many ranges: one number of decimals each, exact, no binary noise.
TEST(ExtendedTicks, LabelsAreConsistentAndExact) {
  const double ranges[][2] = {{0, 1},       {0.1, 0.7},    {-3.3, 7.9},   {0.001, 0.0123},
                              {-250, 1250}, {19.7, 20.4},  {-0.05, 0.05}, {3.14159, 6.28318},
                              {0, 0.9},     {-1e-3, 2e-3}, {1e4, 9e4},    {-7, -2}};
  for (const auto& r : ranges) {
    for (int m = 3; m <= 8; ++m) {
      const TickSet t = extendedTicks(r[0], r[1], m);
      const TickLabels l = labelTicks(t);
      ASSERT_EQ(l.labels.size(), t.values.size());
      std::size_t decimals = std::string::npos;
      for (std::size_t i = 0; i < l.labels.size(); ++i) {
        std::string s = l.labels[i];
        const auto pos = s.find("\u2212");
        if (pos != std::string::npos) s.replace(pos, 3, "-");
        EXPECT_EQ(s.find('e'), std::string::npos) << s;
        EXPECT_LE(s.size(), 9u) << s;
        const auto dot = s.find('.');
        const std::size_t d = dot == std::string::npos ? 0 : s.size() - dot - 1;
        if (decimals == std::string::npos) decimals = d;
        EXPECT_EQ(d, decimals) << "labels of one axis share their decimals: " << s;
        const double back = std::stod(s) * std::pow(10.0, l.scale_exp);
        EXPECT_NEAR(back, t.values[i], 1e-12 * std::max(1.0, std::abs(t.values[i]))) << s;
        EXPECT_EQ(l.labels[i].find('-'), std::string::npos) << "ASCII minus in " << l.labels[i];
      }
    }
  }
}

}  // namespace
}  // namespace spacearm::graphics::plot
