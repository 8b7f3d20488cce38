// The claims audit: which claims a report has evidence for, and the rules of the verdicts.
#include "report/Claims.h"

#include <gtest/gtest.h>

namespace spacearm::report {
namespace {

nlohmann::json run(const std::string& c, const std::string& k, double sse, double os,
                   double chattering, double dV_share, double recovery) {
  nlohmann::json joint = {{"steady_state_error", sse}, {"overshoot_pct", os}};
  return {{"case", c},
          {"controller", k},
          {"joints", {{"2", joint}, {"3", joint}}},
          {"chattering", chattering},
          {"dV_positive_share", dV_share},
          {"recovery_time_s", recovery}};
}

nlohmann::json paperRuns(double fsmpid_sse) {
  nlohmann::json runs = nlohmann::json::array();
  for (const char* c :
       {"paper-step", "paper-disturbance", "paper-step-uncertain", "paper-disturbance-uncertain"})
    for (const char* k : {"fsmpid", "smpid", "fsmpid-literal"})
      runs.push_back(run(c, k, std::string(k) == "fsmpid" ? fsmpid_sse : 1e-9,
                         std::string(k) == "smpid" ? 24.0 : 18.0,
                         std::string(k) == "smpid" ? 16.0 : 30.0, 0.5, 4.9));
  return runs;
}

const nlohmann::json kModel = {{"equivalence_max_dq", 2e-10}, {"equivalence_max_dee", 1e-10}};

TEST(Claims, EveryClaimWithItsEvidence) {
  const auto claims = auditClaims(paperRuns(1e-12), kModel);
  ASSERT_EQ(claims.size(), 6u);
  EXPECT_EQ(claims[0].verdict, "holds");              // equivalence below 1e-8 rad
  EXPECT_EQ(claims[1].verdict, "holds with caveat");  // zero error, but overshoot
  EXPECT_EQ(claims[3].verdict, "does not hold");      // dV > 0 half the time
  EXPECT_EQ(claims[4].verdict, "holds with caveat");  // less overshoot, more chattering
  EXPECT_NE(claims[1].evidence.find("18.0 %"), std::string::npos) << claims[1].evidence;
}

TEST(Claims, VerdictsFollowTheNumbers) {
  EXPECT_EQ(auditClaims(paperRuns(1e-3), kModel)[1].verdict, "does not hold");
  nlohmann::json bad = kModel;
  bad["equivalence_max_dq"] = 1e-6;
  EXPECT_EQ(auditClaims(paperRuns(1e-12), bad)[0].verdict, "does not hold");
  EXPECT_EQ(auditClaims(paperRuns(1e-12), bad)[0].verdict_class, "fails");
}

TEST(Claims, OnlyClaimsWithEvidenceAreAudited) {
  EXPECT_EQ(auditClaims(nlohmann::json::array(), kModel).size(), 1u);
  EXPECT_TRUE(auditClaims(nlohmann::json::array(), nlohmann::json::object()).empty());
}

}  // namespace
}  // namespace spacearm::report
