// The fuzzy map against the reference values of docs/readings.md, the symmetries of Tables 1-3,
// and its behaviour far outside the universe.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "control/FuzzyGainScheduler.h"

namespace spacearm::control {
namespace {

FuzzySchedulerParameters unclamped() {
  FuzzySchedulerParameters p;
  p.clamp_to_universe = false;
  return p;
}

struct ReferencePoint {
  double e, de, KPN, KDN, alpha;
};

// docs/readings.md, "Reference values of the map".
constexpr std::array<ReferencePoint, 4> kReferencePoints = {{
    {0.0, 0.0, 0.715414193622600, 0.715425940985099, 1.751844152816588},
    {1.0, 0.0, 0.991353282027222, 0.059451800673507, 1.057711183273618},
    {0.0, 1.0, 0.057346469965663, 0.993458612735066, 2.704278600434888},
    {0.5, -0.3, 0.808879048992199, 0.494940221653758, 1.530162065573942},
}};

TEST(FuzzyGainScheduler, MatchesTheReferenceValuesClampedAndUnclamped) {
  for (const auto& parameters : {FuzzySchedulerParameters{}, unclamped()}) {
    const FuzzyGainScheduler scheduler(parameters);
    for (const auto& p : kReferencePoints) {
      const ScheduledGains g = scheduler.evaluate(p.e, p.de);
      EXPECT_NEAR(g.KPN, p.KPN, 1e-12) << p.e << ", " << p.de;
      EXPECT_NEAR(g.KDN, p.KDN, 1e-12) << p.e << ", " << p.de;
      EXPECT_NEAR(g.alpha, p.alpha, 1e-12) << p.e << ", " << p.de;
    }
  }
}

TEST(FuzzyGainScheduler, GainsFollowTheRangesAndEq38) {
  const FuzzyGainScheduler scheduler;
  const auto& p = kReferencePoints[3];
  const ScheduledGains g = scheduler.evaluate(p.e, p.de);
  const double KP = 4 + 8 * p.KPN, KD = 2 + 4 * p.KDN;
  EXPECT_NEAR(g.KP, KP, 1e-11);
  EXPECT_NEAR(g.KD, KD, 1e-11);
  EXPECT_NEAR(g.KI, KP * KP / (p.alpha * KD), 1e-10);
}

TEST(FuzzyGainScheduler, TablesAreAsPrinted) {
  // A few entries read off the paper directly (rows e, columns de).
  EXPECT_EQ(table1KPN()[3][3], GainTerm::Big);       // ZO, ZO
  EXPECT_EQ(table1KPN()[3][2], GainTerm::Small);     // ZO, NS
  EXPECT_EQ(table1KPN()[0][0], GainTerm::Small);     // NB, NB
  EXPECT_EQ(table2KDN()[2][3], GainTerm::Small);     // NS, ZO
  EXPECT_EQ(table2KDN()[3][0], GainTerm::Big);       // ZO, NB
  EXPECT_EQ(table3Alpha()[3][0], AlphaTerm::Three);  // ZO, NB
  EXPECT_EQ(table3Alpha()[2][3], AlphaTerm::One);    // NS, ZO
  EXPECT_EQ(table3Alpha()[1][5], AlphaTerm::Two);    // NM, PM
}

// Each printed table is a palindrome along its rows and along its columns, i.e. the consequent
// of (i, j) equals those of (6 - i, j) and (i, 6 - j); with centres symmetric about 0 the map is
// therefore even in e and even in de. The tables are not symmetric under transposition.
template <class Term>
void expectMirrorSymmetric(const RuleTable<Term>& table) {
  for (int i = 0; i < kInputTermCount; ++i)
    for (int j = 0; j < kInputTermCount; ++j) {
      EXPECT_EQ(table[i][j], table[6 - i][j]) << i << ", " << j;
      EXPECT_EQ(table[i][j], table[i][6 - j]) << i << ", " << j;
    }
}

TEST(FuzzyGainScheduler, TablesHaveBothMirrorSymmetriesButNotTransposition) {
  expectMirrorSymmetric(table1KPN());
  expectMirrorSymmetric(table2KDN());
  expectMirrorSymmetric(table3Alpha());
  EXPECT_NE(table1KPN()[0][1], table1KPN()[1][0]);
  EXPECT_NE(table2KDN()[0][1], table2KDN()[1][0]);
  EXPECT_NE(table3Alpha()[0][3], table3Alpha()[3][0]);
}

TEST(FuzzyGainScheduler, MapIsEvenInEachInputAndNotSymmetricInSwappingThem) {
  const FuzzyGainScheduler scheduler(unclamped());
  for (double e = -1.7; e <= 1.7; e += 0.13)
    for (double de = -1.7; de <= 1.7; de += 0.11) {
      const ScheduledGains g = scheduler.evaluate(e, de);
      for (const ScheduledGains& m :
           {scheduler.evaluate(-e, de), scheduler.evaluate(e, -de), scheduler.evaluate(-e, -de)}) {
        EXPECT_NEAR(g.KPN, m.KPN, 1e-14);
        EXPECT_NEAR(g.KDN, m.KDN, 1e-14);
        EXPECT_NEAR(g.alpha, m.alpha, 1e-14);
      }
    }
  // (1, 0) and (0, 1) differ: the reference values.
  EXPECT_GT(std::abs(scheduler.evaluate(1, 0).KPN - scheduler.evaluate(0, 1).KPN), 0.9);
}

// The partial derivatives against central differences of the map itself, inside the universe and
// (unclamped) outside it; 0 where an input is clamped.
TEST(FuzzyGainScheduler, PartialDerivativesAreThoseOfTheMap) {
  const double h = 1e-6;
  for (const bool clamp : {true, false}) {
    FuzzySchedulerParameters p;
    p.clamp_to_universe = clamp;
    const FuzzyGainScheduler scheduler(p);
    for (const auto& [e, de] : {std::pair{0.0, 0.0}, {0.5, -0.3}, {-0.8, 0.65}, {0.13, 0.97}}) {
      const ScheduledGains g = scheduler.evaluate(e, de);
      const ScheduledGains ep = scheduler.evaluate(e + h, de), em = scheduler.evaluate(e - h, de);
      const ScheduledGains dp = scheduler.evaluate(e, de + h), dm = scheduler.evaluate(e, de - h);
      // Central differences of a map with second derivatives of order 10: error ~1e-11, rounding
      // ~1e-16 * 10 / 1e-6 = 1e-9.
      EXPECT_NEAR(g.KP_e, (ep.KP - em.KP) / (2 * h), 1e-7) << e << ", " << de;
      EXPECT_NEAR(g.KP_de, (dp.KP - dm.KP) / (2 * h), 1e-7) << e << ", " << de;
      EXPECT_NEAR(g.KD_e, (ep.KD - em.KD) / (2 * h), 1e-7) << e << ", " << de;
      EXPECT_NEAR(g.KD_de, (dp.KD - dm.KD) / (2 * h), 1e-7) << e << ", " << de;
    }
  }
  const FuzzyGainScheduler unclamped_scheduler(unclamped());
  const ScheduledGains far = unclamped_scheduler.evaluate(1.7, -1.4);
  const ScheduledGains ep = unclamped_scheduler.evaluate(1.7 + h, -1.4);
  const ScheduledGains em = unclamped_scheduler.evaluate(1.7 - h, -1.4);
  EXPECT_NEAR(far.KD_e, (ep.KD - em.KD) / (2 * h), 1e-7);
  EXPECT_GT(std::abs(far.KD_e), 1e-3);  // it does move out there
  const ScheduledGains clamped = FuzzyGainScheduler().evaluate(1.7, -1.4);
  EXPECT_EQ(clamped.KP_e, 0.0);
  EXPECT_EQ(clamped.KD_e, 0.0);
  EXPECT_EQ(clamped.KP_de, 0.0);
  EXPECT_EQ(clamped.KD_de, 0.0);
  EXPECT_NE(FuzzyGainScheduler().evaluate(0.4, -1.4).KD_e, 0.0);  // e alone still inside
}

TEST(FuzzyGainScheduler, ClampedEqualsTheValueAtTheBoundary) {
  const FuzzyGainScheduler scheduler;
  const struct {
    double e, de, e_boundary, de_boundary;
  } cases[] = {{5, 0.3, 1, 0.3},
               {-2, 0.3, -1, 0.3},
               {0.4, -7, 0.4, -1},
               {1e3, -1e6, 1, -1},
               {-1.0000001, 3, -1, 1}};
  for (const auto& c : cases) {
    const ScheduledGains g = scheduler.evaluate(c.e, c.de);
    const ScheduledGains b = scheduler.evaluate(c.e_boundary, c.de_boundary);
    EXPECT_EQ(g.KPN, b.KPN);
    EXPECT_EQ(g.KDN, b.KDN);
    EXPECT_EQ(g.alpha, b.alpha);
  }
  // ... and the boundary value differs from the unclamped value outside.
  EXPECT_GT(std::abs(FuzzyGainScheduler(unclamped()).evaluate(1.5, 0).KDN -
                     scheduler.evaluate(1.5, 0).KDN),
            1e-3);
}

TEST(FuzzyGainScheduler, FiniteFarOutsideTheUniverse) {
  // The plain formula: exp(-(1e3 - c)^2 / 0.18) is 0 for every term, so it would give 0/0 there.
  EXPECT_EQ(std::exp(-(1e3 - 1) * (1e3 - 1) / 0.18), 0.0);
  const FuzzyGainScheduler scheduler(unclamped());
  for (double e : {1e3, -1e3, 13.0, -40.0, 1e300, std::numeric_limits<double>::infinity()})
    for (double de : {-1e6, 1e6, 0.0, 0.2, -25.0}) {
      const ScheduledGains g = scheduler.evaluate(e, de);
      EXPECT_TRUE(std::isfinite(g.KPN) && std::isfinite(g.KDN) && std::isfinite(g.alpha) &&
                  std::isfinite(g.KI))
          << e << ", " << de;
      EXPECT_GE(g.KPN, 0);
      EXPECT_LE(g.KPN, 1);
      EXPECT_GE(g.KDN, 0);
      EXPECT_LE(g.KDN, 1);
      EXPECT_GE(g.alpha, 1);
      EXPECT_LE(g.alpha, 3);
    }
}

TEST(FuzzyGainScheduler, FarOutsideOnlyTheOutermostTermsFire) {
  // At e = 1e3, de = -1e6 the PB term of e and the NB term of de dominate every other term by
  // a factor exp(-huge): the map is the consequent of rule (PB, NB) exactly: S, B, 1.
  const FuzzyGainScheduler scheduler(unclamped());
  const ScheduledGains g = scheduler.evaluate(1e3, -1e6);
  EXPECT_EQ(g.KPN, 0.0);
  EXPECT_EQ(g.KDN, 1.0);
  EXPECT_EQ(g.alpha, 1.0);

  // At e = 20 only row PB of e remains: a one-input centre average over de, computed here
  // with the plain formula (de inside the universe, no underflow).
  const double de = 0.37;
  double num_p = 0, num_d = 0, num_a = 0, den = 0;
  const double y_p[7] = {0, 1, 1, 1, 1, 1, 0};  // Table 1, row PB
  const double y_d[7] = {1, 0, 0, 0, 0, 0, 1};  // Table 2, row PB
  for (int j = 0; j < 7; ++j) {
    const double c = -1 + j / 3.0;
    const double mu = std::exp(-(de - c) * (de - c) / (2 * 0.3 * 0.3));
    num_p += y_p[j] * mu;
    num_d += y_d[j] * mu;
    num_a += 1 * mu;  // Table 3, row PB: all 1
    den += mu;
  }
  const ScheduledGains h = scheduler.evaluate(20, de);
  EXPECT_NEAR(h.KPN, num_p / den, 1e-14);
  EXPECT_NEAR(h.KDN, num_d / den, 1e-14);
  EXPECT_NEAR(h.alpha, num_a / den, 1e-14);
}

TEST(FuzzyGainScheduler, NanInGivesNanOut) {
  const FuzzyGainScheduler scheduler(unclamped());
  EXPECT_TRUE(std::isnan(scheduler.evaluate(std::nan(""), 0).KPN));
}

TEST(FuzzyGainScheduler, OutputCentresAndRangesAreParameters) {
  FuzzySchedulerParameters p;
  p.small = 0.2;
  p.big = 0.6;
  p.alpha_levels = {2, 4, 6};
  p.ranges = GainRanges{1, 3, 1, 2};
  const ScheduledGains g = FuzzyGainScheduler(p).evaluate(0, 0);
  // The centre average is affine in the output centres.
  const auto& r = kReferencePoints[0];
  EXPECT_NEAR(g.KPN, 0.2 + 0.4 * r.KPN, 1e-12);
  EXPECT_NEAR(g.KDN, 0.2 + 0.4 * r.KDN, 1e-12);
  EXPECT_NEAR(g.alpha, 2 * r.alpha, 1e-12);
  EXPECT_NEAR(g.KP, 1 + 2 * g.KPN, 1e-12);
  EXPECT_NEAR(g.KD, 1 + 1 * g.KDN, 1e-12);
}

TEST(FuzzyGainScheduler, RejectsInvalidParameters) {
  FuzzySchedulerParameters p;
  p.error.sigma = 0;
  EXPECT_THROW(FuzzyGainScheduler{p}, std::invalid_argument);
  p = {};
  p.error_rate.universe_min = 2;
  EXPECT_THROW(FuzzyGainScheduler{p}, std::invalid_argument);
}

TEST(FuzzyGainScheduler, MembershipIsTheGaussianOfFigure5) {
  const FuzzyInputParameters input;
  EXPECT_DOUBLE_EQ(membership(input, InputTerm::PS, 1.0 / 3), 1.0);
  EXPECT_NEAR(membership(input, InputTerm::ZO, 0.3), std::exp(-0.5), 1e-15);
}

}  // namespace
}  // namespace spacearm::control
