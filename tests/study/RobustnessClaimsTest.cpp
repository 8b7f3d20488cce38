// The claims audit with the robustness and tuning study's evidence: the uncertainty claim's
// sweep rule, the fuzzy-tuning claim's rule on the centre and tuned gains, and the audit of the
// paper's system only.
#include <gtest/gtest.h>

#include "AuditedRunFixture.h"
#include "study/Claims.h"

namespace spacearm::study {
namespace {

AuditedRun run(const std::string& controller, bool disturbed, bool exact, double os, double ch) {
  fixture::RunChoice c;
  c.controller = controller;
  c.exact = exact;
  c.disturbance = {disturbed ? 1.0 : 0.0, 0.0};
  c.k1 = 1.0;
  c.overshoot_pct = os;
  c.chattering = ch;
  c.recovery_time_s = 4.9;
  return fixture::auditedRun(c);
}

std::vector<AuditedRun> runs() {
  std::vector<AuditedRun> out;
  for (bool disturbed : {false, true})
    for (bool exact : {true, false}) {
      out.push_back(run("fsmpid", disturbed, exact, 18, 30));
      out.push_back(run("smpid", disturbed, exact, 24, 16));
    }
  return out;
}

const ModelClaimsEvidence kModel{2e-10, 1e-10};

const Claim& named(const std::vector<Claim>& claims, const std::string& start) {
  for (const auto& c : claims)
    if (c.claim.rfind(start, 0) == 0) return c;
  throw std::runtime_error("no claim " + start);
}

RobustnessClaimsEvidence sweep(long ok, long settled, double median, double max) {
  RobustnessClaimsEvidence e;
  e.sweep_case = "robustness-step";
  e.sweep_duration = 10;
  e.spread = 0.2;
  e.runs = 16;
  e.fsmpid_ok = ok;
  e.fsmpid_settled = settled;
  e.fsmpid_worst_sse = 1.1e-4;
  e.fsmpid_iae_median = median;
  e.fsmpid_iae_max = max;
  return e;
}

TEST(RobustnessClaims, TheUncertaintyClaimNeedsEveryDrawnPlantHandled) {
  const std::string claim = "Section 1";
  EXPECT_EQ(named(auditClaims(runs(), kModel), claim).verdict, Verdict::Holds);
  const Claim all = named(auditClaims(runs(), kModel, sweep(16, 16, 1.15, 1.16)), claim);
  EXPECT_EQ(all.verdict, Verdict::Holds);
  EXPECT_NE(all.evidence.find("Over 16 plants"), std::string::npos) << all.evidence;
  EXPECT_NE(all.evidence.find("\u00b120 %"), std::string::npos) << all.evidence;
  EXPECT_NE(all.evidence.find("finished 16 of 16, settled in 16"), std::string::npos);
  // The error at the end of the short horizon is cited, not judged.
  EXPECT_NE(all.evidence.find("0.00011 rad"), std::string::npos) << all.evidence;
  // A run that fails, one that never settles, one far worse than the rest: not handled.
  EXPECT_EQ(named(auditClaims(runs(), kModel, sweep(15, 15, 1.15, 1.16)), claim).verdict,
            Verdict::DoesNotHold);
  EXPECT_EQ(named(auditClaims(runs(), kModel, sweep(16, 15, 1.15, 1.16)), claim).verdict,
            Verdict::DoesNotHold);
  EXPECT_EQ(named(auditClaims(runs(), kModel, sweep(16, 16, 1.0, 1.11)), claim).verdict,
            Verdict::DoesNotHold);
  EXPECT_EQ(named(auditClaims(runs(), kModel, sweep(16, 16, 1.0, 1.1)), claim).verdict,
            Verdict::Holds);
}

MetricComparison compared(const std::string& c, const char* key, double f, double centre,
                          double tuned) {
  for (const auto& m : comparedMetrics())
    if (std::string(m.key) == key) {
      const bool oc = beatsBy(f, centre, m), ot = beatsBy(f, tuned, m);
      return {
          c,
          m,
          f,
          centre,
          tuned,
          oc && ot ? Beats::Both : oc ? Beats::CentreOnly : ot ? Beats::TunedOnly : Beats::Neither};
    }
  throw std::runtime_error(key);
}

TEST(RobustnessClaims, FuzzyTuningAgainstTheCentreAndTheTunedGains) {
  const std::string claim = "Section 4";
  RobustnessClaimsEvidence e;
  e.tune_evaluations = 16;
  // fsmpid beats both on overshoot and chattering in both cases: holds.
  e.comparisons = {compared("a", "overshoot_pct", 18, 24, 31),
                   compared("a", "chattering", 10, 15, 30), compared("a", "iae", 1.15, 1.17, 0.7),
                   compared("b", "overshoot_pct", 19, 25, 34),
                   compared("b", "chattering", 10, 20, 36)};
  const Claim holds = named(auditClaims(runs(), kModel, e), claim);
  EXPECT_EQ(holds.verdict, Verdict::Holds) << holds.evidence;
  EXPECT_NE(holds.evidence.find("a: overshoot (worst joint) 18 vs 24 (centre) and 31 (tuned)"),
            std::string::npos)
      << holds.evidence;
  EXPECT_NE(holds.evidence.find("a budget of 16 runs"), std::string::npos);
  // The centre gains chatter less (as measured in the paper's cases): a caveat, named.
  e.comparisons[1] = compared("a", "chattering", 30, 15, 30);
  const Claim caveat = named(auditClaims(runs(), kModel, e), claim);
  EXPECT_EQ(caveat.verdict, Verdict::HoldsWithCaveat);
  EXPECT_NE(caveat.evidence.find("The centre gains match or beat fsmpid on: a chattering"),
            std::string::npos)
      << caveat.evidence;
  EXPECT_NE(caveat.evidence.find("The tuned fixed gains match or beat fsmpid on: a chattering"),
            std::string::npos)
      << caveat.evidence;
  // Within the metrics' accuracy is not a win: 0.05 % less overshoot than the centre.
  e.comparisons[3] = compared("b", "overshoot_pct", 24.99, 25, 34);
  EXPECT_EQ(named(auditClaims(runs(), kModel, e), claim).verdict, Verdict::DoesNotHold);
}

TEST(RobustnessClaims, OnlyThePaperSystemIsJudgedWhenThereIsOne) {
  std::vector<AuditedRun> all = runs();
  // Another system's short case that has not settled: left out beside the paper's.
  AuditedRun other = run("fsmpid", false, true, 32, 800);
  other.paper_system = false;
  other.metrics.joints[0].steady_state_error_tail = 0.026;
  all.push_back(other);
  const Claim zero = named(auditClaims(all, kModel), "Abstract");
  EXPECT_NE(zero.evidence.find("below 1e-6 rad"), std::string::npos) << zero.evidence;
  // A report of other systems only is judged on them.
  for (auto& r : all) r.paper_system = false;
  EXPECT_NE(named(auditClaims(all, kModel), "Abstract").evidence.find("0.026 rad"),
            std::string::npos);
}

}  // namespace
}  // namespace spacearm::study
