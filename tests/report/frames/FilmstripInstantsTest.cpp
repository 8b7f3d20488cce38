// The filmstrip's instants: on made-up errors whose peaks and settling are known by hand.
#include "report/frames/FilmstripInstants.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spacearm::report {
namespace {

// One joint over [0, 40] s at 0.01 s: a step at 0 answered by e = cos(pi t) exp(-t) (its first
// overshoot, e < 0, peaks near t = 1 - atan(1/pi)/pi ~ 0.90 s), and from a disturbance at 20 s
// e = (t - 20) exp(-(t - 20)) (peak at 21 s, 1/e).
sim::Trace stepAndDisturbance(bool disturbed) {
  sim::Trace tr({"t", "q2", "e2"});
  for (long i = 0; i <= 4000; ++i) {
    const double t = sim::gridPoint(0.0, 0.01, i);
    double e = std::cos(M_PI * t) * std::exp(-t);
    if (disturbed && t >= 20) e += (t - 20) * std::exp(-(t - 20));
    tr.appendRow({t, 1 - e, e});
  }
  return tr;
}

// The last row where |e| >= band on [from, to), the next row's time (the settling instant).
double settledAt(const sim::Trace& tr, double from, double to, double band) {
  const auto &t = tr.column("t"), &e = tr.column("e2");
  double last = from;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] < to && std::abs(e[i]) >= band) last = t[i + 1];
  return last;
}

TEST(FilmstripInstants, AStepCaseShowsItsTransientNotSixSettledPoses) {
  const sim::Trace tr = stepAndDisturbance(false);
  const auto in = filmstripInstants(tr, {0.0}, std::nullopt, true, 6);
  ASSERT_EQ(in.size(), 6u);
  // The edge at the start, the overshoot peak, settling at 2 % of e(0) = 1; no end tile (the
  // pose there is the settled one), and three halfway tiles inside the transient.
  EXPECT_EQ(in[0].t, 0.0);
  EXPECT_EQ(in[0].what, "start");
  std::optional<double> peak, settled;
  for (const auto& i : in) {
    if (i.what == "peak overshoot") peak = i.t;
    if (i.what == "settled") settled = i.t;
    EXPECT_NE(i.what, "end");
  }
  ASSERT_TRUE(peak && settled);
  EXPECT_NEAR(*peak, 1 - std::atan(1 / M_PI) / M_PI, 0.006);
  EXPECT_DOUBLE_EQ(*settled, settledAt(tr, 0, 41, 0.02));
  // |cos(pi t)| exp(-t) >= 0.02 last at t = 3.31 (past the crest at 3; the next, exp(-4), is
  // below).
  EXPECT_DOUBLE_EQ(*settled, 3.32);
  for (const auto& i : in) EXPECT_LE(i.t, *settled);
  for (std::size_t k = 1; k < in.size(); ++k) EXPECT_LT(in[k - 1].t, in[k].t);
  EXPECT_EQ(filmstripLabel(in[0]), "t = 0.00 s\nstart");
}

TEST(FilmstripInstants, TheDisturbanceOnsetAndItsPeakErrorAreShown) {
  const sim::Trace tr = stepAndDisturbance(true);
  const auto in = filmstripInstants(tr, {0.0}, 20.0, true, 6);
  ASSERT_EQ(in.size(), 6u);
  std::vector<std::string> what;
  for (const auto& i : in) what.push_back(i.what);
  // Start, peak overshoot, settled, onset, peak error, settled after the onset: six of six.
  EXPECT_EQ(what, (std::vector<std::string>{"start", "peak overshoot", "settled", "disturbance on",
                                            "peak error", "settled"}));
  EXPECT_EQ(in[3].t, 20.0);
  EXPECT_NEAR(in[4].t, 21.0, 0.011);
  // 2 % of the peak 1/e after the onset.
  EXPECT_DOUBLE_EQ(in[5].t, settledAt(tr, 20, 41, 0.02 * std::exp(-1.0)));
  EXPECT_DOUBLE_EQ(in[5].t, 26.84);
}

TEST(FilmstripInstants, ARunThatIsNotSettledHasNoSettledTile) {
  // The same trace, judged not settled (as the run's verdict says of a joint that never comes
  // back): its errors fall under 2 % of e(0), but no tile may be called settled, and the end is
  // shown instead.
  const sim::Trace tr = stepAndDisturbance(false);
  const auto in = filmstripInstants(tr, {0.0}, std::nullopt, false, 6);
  ASSERT_EQ(in.size(), 6u);
  for (const auto& i : in) EXPECT_NE(i.what, "settled");
  EXPECT_EQ(in.back().what, "end");
  EXPECT_EQ(in.back().t, tr.column("t").back());
}

TEST(FilmstripInstants, AnOpenLoopTraceHasItsStartEndAndEvenTiles) {
  sim::Trace tr({"t", "q2"});
  for (long i = 0; i <= 100; ++i) tr.appendRow({sim::gridPoint(0.0, 0.1, i), 0.0});
  const auto in = filmstripInstants(tr, {}, std::nullopt, true, 5);
  ASSERT_EQ(in.size(), 5u);
  EXPECT_EQ(in.front().what, "start");
  EXPECT_EQ(in.back().what, "end");
  // Only the start and the end are known instants here: the three others halve the largest gaps
  // of the whole run, the earlier of two equal ones first.
  EXPECT_EQ(in[2].t, 5.0);
  EXPECT_EQ(in[1].t, 2.5);
  EXPECT_EQ(in[3].t, 7.5);
}

}  // namespace
}  // namespace spacearm::report
