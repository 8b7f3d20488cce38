// The claims audit: which claims a report has evidence for, the rules of the verdicts, and
// evidence sentences that follow the numbers of the runs.
#include "study/Claims.h"

#include <gtest/gtest.h>

namespace spacearm::study {
namespace {

enum class Kind { Step, Disturbance, StepUncertain, DisturbanceUncertain };

AuditedRun run(Kind kind, const std::string& controller, double sse, double os, double chattering,
               double dV_share, double recovery, double final_S = -0.9) {
  AuditedRun r;
  r.case_name = "case";
  r.controller = control::controllerKindNamed(controller).value();
  r.exact_model = kind == Kind::Step || kind == Kind::Disturbance;
  r.model_error = r.exact_model ? 0.0 : 0.2;
  r.step_references = true;
  const bool disturbed = kind == Kind::Disturbance || kind == Kind::DisturbanceUncertain;
  r.disturbance = {disturbed ? 1.0 : 0.0, 0.0};
  r.k1 = 1.0;
  r.k2 = 0.1;
  r.delta = 0.05;
  r.final_S = {disturbed ? final_S : 0.0, 0.0};
  sim::JointMetrics j;
  j.steady_state_error_tail = sse;
  j.overshoot_pct = os;
  r.metrics.joints = {j, j};
  r.metrics.chattering = chattering;
  r.metrics.dV_rising_share = dV_share;
  if (disturbed) r.metrics.recovery_time_s = recovery;
  return r;
}

std::vector<AuditedRun> paperRuns(double fsmpid_sse, double final_S = -0.9) {
  std::vector<AuditedRun> runs;
  for (Kind k : {Kind::Step, Kind::Disturbance, Kind::StepUncertain, Kind::DisturbanceUncertain})
    for (const std::string c : {"fsmpid", "smpid", "fsmpid-literal"})
      runs.push_back(run(k, c, c == "fsmpid" ? fsmpid_sse : 1e-9, c == "smpid" ? 24.0 : 18.0,
                         c == "smpid" ? 16.0 : 30.0, 0.5, 4.9, final_S));
  return runs;
}

const ModelClaimsEvidence kModel{2e-10, 1e-10};

TEST(Claims, EveryClaimWithItsEvidence) {
  const auto claims = auditClaims(paperRuns(1e-12), kModel);
  ASSERT_EQ(claims.size(), 6u);
  EXPECT_EQ(claims[0].verdict, Verdict::Holds);            // equivalence below 1e-8 rad
  EXPECT_EQ(claims[1].verdict, Verdict::HoldsWithCaveat);  // zero error, but overshoot
  EXPECT_EQ(claims[3].verdict, Verdict::DoesNotHold);      // dV > 0 half the time
  EXPECT_EQ(claims[4].verdict, Verdict::HoldsWithCaveat);  // less overshoot, more chattering
  EXPECT_NE(claims[1].evidence.find("18.0 %"), std::string::npos) << claims[1].evidence;
  // An error at the integrator's noise level is a bound, not a number; above it, the number.
  EXPECT_NE(claims[1].evidence.find("error (max |e| over the last 10 % of the time since the "
                                    "last reference change) below 1e-6 rad"),
            std::string::npos)
      << claims[1].evidence;
  EXPECT_EQ(claims[1].evidence.find("1e-12"), std::string::npos) << claims[1].evidence;
  const auto above = auditClaims(paperRuns(3.5e-5), kModel)[1].evidence;
  EXPECT_NE(above.find(") 3.5e-05 rad"), std::string::npos) << above;
  EXPECT_EQ(toString(Verdict::HoldsWithCaveat), "holds with caveat");
  EXPECT_EQ(badgeClass(Verdict::DoesNotHold), "fails");
}

TEST(Claims, VerdictsFollowTheNumbers) {
  EXPECT_EQ(auditClaims(paperRuns(1e-3), kModel)[1].verdict, Verdict::DoesNotHold);
  EXPECT_EQ(auditClaims(paperRuns(1e-12), {1e-6, 1e-6})[0].verdict, Verdict::DoesNotHold);
  // No overshoot to speak of: zero error holds without a caveat, and the text says so.
  auto runs = paperRuns(1e-12);
  for (auto& r : runs)
    for (auto& j : r.metrics.joints) j.overshoot_pct = 2.0;
  const Claim zero = auditClaims(runs, kModel)[1];
  EXPECT_EQ(zero.verdict, Verdict::Holds);
  EXPECT_EQ(zero.evidence.find("overshoots"), std::string::npos) << zero.evidence;
  // V never rising: no sentence about the indefinite term.
  for (auto& r : runs) r.metrics.dV_rising_share = 0.0;
  const Claim lyapunov = auditClaims(runs, kModel)[3];
  EXPECT_EQ(lyapunov.verdict, Verdict::HoldsWithCaveat);
  EXPECT_EQ(lyapunov.evidence.find("sign-indefinite"), std::string::npos) << lyapunov.evidence;
}

// The sliding surface's end value is the run's, and the predicted -(d - k2)/k1 is computed.
TEST(Claims, DisturbanceEvidenceIsComputedFromTheRun) {
  const Claim outside = auditClaims(paperRuns(1e-12, -0.9), kModel)[2];
  EXPECT_NE(outside.evidence.find("S2 ends at -0.9, outside the boundary layer"), std::string::npos)
      << outside.evidence;
  EXPECT_NE(outside.evidence.find("= -0.9:"), std::string::npos) << outside.evidence;
  EXPECT_EQ(outside.verdict, Verdict::HoldsWithCaveat);
  EXPECT_NE(outside.evidence.find("off by up to 20 %"), std::string::npos) << outside.evidence;
  const Claim inside = auditClaims(paperRuns(1e-12, -0.01), kModel)[2];
  EXPECT_NE(inside.evidence.find("S2 ends inside the boundary layer (-0.01"), std::string::npos)
      << inside.evidence;
  EXPECT_EQ(inside.evidence.find("-0.9"), std::string::npos) << inside.evidence;
  EXPECT_EQ(inside.verdict, Verdict::Holds);
}

// A disturbance run that never recovers says so, not "after inf s".
TEST(Claims, ARunThatNeverRecoversIsSaidToNeverComeBack) {
  auto runs = paperRuns(1e-12);
  for (auto& r : runs)
    if (r.disturbance[0] != 0) r.metrics.recovery_time_s.reset();
  const Claim c = auditClaims(runs, kModel)[2];
  EXPECT_NE(c.evidence.find("the error never came back under 1e-3 rad by the end of the run"),
            std::string::npos)
      << c.evidence;
  EXPECT_EQ(c.evidence.find("inf"), std::string::npos) << c.evidence;
  EXPECT_EQ(c.verdict, Verdict::DoesNotHold);
  const Claim back = auditClaims(paperRuns(1e-12), kModel)[2];
  EXPECT_NE(back.evidence.find("back under 1e-3 rad after 4.9 s"), std::string::npos)
      << back.evidence;
}

TEST(Claims, OnlyClaimsWithEvidenceAreAudited) {
  EXPECT_EQ(auditClaims({}, kModel).size(), 1u);
  EXPECT_TRUE(auditClaims({}, {}).empty());
  // Cases are told apart by what they are, not by their names: only step cases without a
  // disturbance here, so no disturbance or uncertainty claim.
  std::vector<AuditedRun> steps;
  for (const std::string c : {"fsmpid", "smpid"})
    steps.push_back(run(Kind::Step, c, 1e-9, 18.0, 30.0, 0.0, 0.0));
  const auto claims = auditClaims(steps, {});
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_EQ(claims[0].claim.rfind("Abstract", 0), 0u);
  EXPECT_EQ(claims[1].claim.rfind("Section 4", 0), 0u);
}

AuditedRun taskRun(const std::string& name, control::TaskMode mode, double base_rate,
                   double ee_error, double travel) {
  AuditedRun r;
  r.case_name = name;
  r.controller = control::ControllerKind::GjmRmrc;
  r.paper_system = false;
  r.task_mode = mode;
  r.joint_travel_max = travel;
  r.joint_travel_joint = 4;
  r.metrics.base_rotation_max = base_rate;
  sim::TaskMetrics t;
  t.base_rate_max = base_rate;
  t.ee_error_final = ee_error;
  r.metrics.task = t;
  return r;
}

// Beyond the paper: the reactionless claim appears only with an rns run, after the paper's, and
// holds only when every rns run keeps the base rate below 1e-6 rad/s, ends within 1e-6 m and
// turns a joint by more than 0.5 rad; a run of the paper's system does not hide it.
TEST(Claims, ReactionlessMotionJudgedOnTheRnsRuns) {
  using control::TaskMode;
  EXPECT_EQ(auditClaims(paperRuns(1e-12), kModel).size(), 6u);
  std::vector<AuditedRun> runs = paperRuns(1e-12);
  runs.push_back(taskRun("reach", TaskMode::Rmrc, 0.06, 2e-11, 0.29));
  EXPECT_EQ(auditClaims(runs, kModel).size(), 6u);
  runs.push_back(taskRun("reach-rns", TaskMode::Rns, 1e-12, 3e-12, 1.06));
  const auto claims = auditClaims(runs, kModel);
  ASSERT_EQ(claims.size(), 7u);
  const Claim& c = claims.back();
  EXPECT_EQ(c.claim.rfind("Beyond the paper", 0), 0u);
  EXPECT_EQ(c.verdict, Verdict::Holds);
  EXPECT_NE(c.evidence.find("reach-rns (rns): base rate at most 1e-12 rad/s"), std::string::npos)
      << c.evidence;
  EXPECT_NE(c.evidence.find("joint 6 travels 1.06 rad"), std::string::npos) << c.evidence;
  EXPECT_NE(c.evidence.find("reach (rmrc): base rate at most 0.06 rad/s"), std::string::npos);
  for (const AuditedRun& bad : {taskRun("r", TaskMode::Rns, 2e-6, 3e-12, 1.06),
                                taskRun("r", TaskMode::Rns, 1e-12, 2e-6, 1.06),
                                taskRun("r", TaskMode::Rns, 1e-12, 3e-12, 0.4)}) {
    std::vector<AuditedRun> with = runs;
    with.push_back(bad);
    EXPECT_EQ(auditClaims(with, kModel).back().verdict, Verdict::DoesNotHold) << bad.case_name;
  }
}

}  // namespace
}  // namespace spacearm::study
