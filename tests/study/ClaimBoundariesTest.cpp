// The claims' verdicts at the edges of their rules: each expected verdict is worked out here from
// the rule's definition (docs/readings.md, docs/metrics.md), not read from the evidence text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "AuditedRunFixture.h"
#include "study/Claims.h"

namespace spacearm::study {
namespace {

constexpr double kDelta = 0.05, kK1 = 2.0, kK2 = 0.1;

// An fsmpid run (or `controller`'s) on the paper's system; `disturbance` on joint 3 only.
AuditedRun run(const char* controller, bool exact, double disturbance, double final_S = 0) {
  fixture::RunChoice c;
  c.controller = controller;
  c.exact = exact;
  c.disturbance = {0.0, disturbance};
  c.final_S = {0.0, final_S};
  c.k1 = kK1;
  c.k2 = kK2;
  c.delta = kDelta;
  return fixture::auditedRun(c);
}

// The step and the disturbance case of fsmpid and smpid, exact model.
std::vector<AuditedRun> runs(double final_S, double disturbance = -0.5) {
  return {run("fsmpid", true, 0), run("fsmpid", true, disturbance, final_S), run("smpid", true, 0),
          run("smpid", true, disturbance, final_S)};
}

const ModelClaimsEvidence kModel{2e-10, 1e-10};

const Claim& named(const std::vector<Claim>& claims, const std::string& start) {
  for (const auto& c : claims)
    if (c.claim.rfind(start, 0) == 0) return c;
  throw std::runtime_error("no claim " + start);
}

Verdict uncertainty(const std::vector<AuditedRun>& r) {
  return named(auditClaims(r, kModel), "Section 1").verdict;
}

std::string g3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// Inside the boundary layer means |S| <= delta: at delta itself the sliding mode holds, and the
// least step past it is the caveat.
TEST(ClaimBoundaries, TheSlidingSurfaceAtTheEdgeOfTheBoundaryLayer) {
  for (double S :
       {kDelta, -kDelta, std::nextafter(kDelta, 1.0), -std::nextafter(kDelta, 1.0), 0.0, 0.3}) {
    const Verdict expected = std::abs(S) <= kDelta ? Verdict::Holds : Verdict::HoldsWithCaveat;
    EXPECT_EQ(uncertainty(runs(S)), expected) << "S = " << S;
  }
}

// Outside the layer the sentence cites the rest point of k1 S + k2 = -d on the disturbed joint.
TEST(ClaimBoundaries, TheRestPointOutsideTheLayerIsComputedFromTheRun) {
  const double d = -0.5, S = 0.2;
  const double predicted = -(d + kK2) / kK1;  // d < 0: sat(S/delta) = +1 at rest
  const Claim c = named(auditClaims(runs(S, d), kModel), "Section 1");
  EXPECT_EQ(c.verdict, Verdict::HoldsWithCaveat);
  EXPECT_NE(c.evidence.find("S3 ends at " + g3(S) + ", outside"), std::string::npos) << c.evidence;
  EXPECT_NE(c.evidence.find(" = " + g3(predicted) + ":"), std::string::npos) << c.evidence;
}

// A disturbance never recovered from (no recovery time): not handled, whatever the surface.
TEST(ClaimBoundaries, ANeverRecoveredDisturbanceIsNotHandled) {
  std::vector<AuditedRun> r = runs(0.0);
  r[1].metrics.recovery_time_s.reset();
  EXPECT_EQ(uncertainty(r), Verdict::DoesNotHold);
}

// Zero error: every fsmpid steady-state error below 1e-4 rad; a step overshoot above 5 % is the
// caveat.
TEST(ClaimBoundaries, ZeroErrorAndItsOvershootCaveat) {
  for (double sse : {std::nextafter(1e-4, 0.0), 1e-4})
    for (double os : {5.0, std::nextafter(5.0, 6.0)}) {
      std::vector<AuditedRun> r = runs(0.0);
      r[0].metrics.joints[1].steady_state_error_tail = sse;
      r[0].metrics.joints[0].overshoot_pct = os;
      const Verdict expected = !(sse < 1e-4) ? Verdict::DoesNotHold
                               : os > 5      ? Verdict::HoldsWithCaveat
                                             : Verdict::Holds;
      EXPECT_EQ(named(auditClaims(r, kModel), "Abstract").verdict, expected)
          << "sse " << sse << ", overshoot " << os;
    }
}

// Equivalence: the largest joint-angle difference below 1e-8 rad.
TEST(ClaimBoundaries, EquivalenceBelowItsBound) {
  for (double dq : {std::nextafter(1e-8, 0.0), 1e-8}) {
    const Verdict expected = dq < 1e-8 ? Verdict::Holds : Verdict::DoesNotHold;
    EXPECT_EQ(named(auditClaims({}, {dq, 1e-10}), "Section 2").verdict, expected) << dq;
  }
}

// V rising for any share of the time outside the layer refutes the Lyapunov claim; never rising
// is no proof, so a caveat at best.
TEST(ClaimBoundaries, AnyRiseOfVRefutesTheLyapunovClaim) {
  for (double share : {0.0, 1e-12}) {
    std::vector<AuditedRun> r = runs(0.0);
    r[1].metrics.dV_rising_share = share;
    const Verdict expected = share > 0 ? Verdict::DoesNotHold : Verdict::HoldsWithCaveat;
    EXPECT_EQ(named(auditClaims(r, kModel), "Eqs.").verdict, expected) << share;
  }
}

// Without the study, fsmpid against smpid in the step case: less overshoot (strictly), and no
// more chattering for no caveat.
TEST(ClaimBoundaries, StepTuningOnOvershootAndChattering) {
  for (double os_smpid : {2.0, std::nextafter(2.0, 3.0)})
    for (double ch_smpid : {10.0, std::nextafter(10.0, 0.0)}) {
      std::vector<AuditedRun> r = runs(0.0);
      r[2].metrics.joints[0].overshoot_pct = os_smpid;
      r[2].metrics.chattering = ch_smpid;
      const Verdict expected = !(2.0 < os_smpid)  ? Verdict::DoesNotHold
                               : 10.0 <= ch_smpid ? Verdict::Holds
                                                  : Verdict::HoldsWithCaveat;
      EXPECT_EQ(named(auditClaims(r, kModel), "Section 4").verdict, expected)
          << "smpid overshoot " << os_smpid << ", chattering " << ch_smpid;
    }
}

// The printed lambdas: working (below 1e-4 rad) is still a caveat, their sigma_r not being S's.
TEST(ClaimBoundaries, ThePrintedLambdas) {
  for (double sse : {std::nextafter(1e-4, 0.0), 1e-4}) {
    std::vector<AuditedRun> r = runs(0.0);
    r.push_back(run("fsmpid-literal", true, 0));
    r.back().metrics.joints[0].steady_state_error_tail = sse;
    const Verdict expected = sse < 1e-4 ? Verdict::HoldsWithCaveat : Verdict::DoesNotHold;
    EXPECT_EQ(named(auditClaims(r, kModel), "Section 5").verdict, expected) << sse;
  }
}

MetricComparison compared(const std::string& c, const char* key, Beats beats) {
  for (const auto& m : comparedMetrics())
    if (std::string(m.key) == key) return {c, m, 1, 2, 3, beats};
  throw std::runtime_error(key);
}

// With the study: holds when fsmpid beats both fixed gains on overshoot and chattering in every
// case (IAE is cited, not judged); a caveat when it beats at least the centre gains' overshoot in
// every case; a case without an overshoot to judge gives no caveat.
TEST(ClaimBoundaries, FuzzyTuningOnTheStudysComparisons) {
  RobustnessClaimsEvidence e;
  e.tune_evaluations = 8;
  auto verdict = [&] { return named(auditClaims(runs(0.0), kModel, e), "Section 4").verdict; };
  e.comparisons = {compared("a", "overshoot_pct", Beats::Both),
                   compared("a", "chattering", Beats::Both), compared("a", "iae", Beats::Neither)};
  EXPECT_EQ(verdict(), Verdict::Holds);
  e.comparisons[1].beats = Beats::CentreOnly;
  EXPECT_EQ(verdict(), Verdict::HoldsWithCaveat);
  e.comparisons[0].beats = Beats::TunedOnly;
  EXPECT_EQ(verdict(), Verdict::DoesNotHold);
  e.comparisons[0].beats = Beats::CentreOnly;
  EXPECT_EQ(verdict(), Verdict::HoldsWithCaveat);
  e.comparisons.push_back(compared("b", "chattering", Beats::Both));
  EXPECT_EQ(verdict(), Verdict::DoesNotHold);
  e.comparisons = {compared("b", "chattering", Beats::Both)};
  EXPECT_EQ(verdict(), Verdict::Holds);
}

}  // namespace
}  // namespace spacearm::study
