// The claims audit on converged numbers only: the paper's cases, shortened, with their own
// integrator (CPodes at 1e-10) and with RK-Merson at 1e-12 give the same verdicts, and every
// metric the audit cites moves by at most 1 % between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "report/audit/AuditedRuns.h"
#include "scenario/EmbeddedScenarios.h"
#include "study/Claims.h"

namespace spacearm::report {
namespace {

// The cases the claims read (each kind of case of the audit: exact and uncertain step, and
// disturbance), half as long: the step cases over 20 s, the disturbance from 10 s of 20 s; the
// controllers the claims name. Long enough that the verdicts are those of the full cases. With
// `reference`, RK-Merson at 1e-12 in place of the files' integrator.
std::vector<ReportCase> paperCases(bool reference) {
  std::vector<ReportCase> cases;
  for (const char* name : {"paper-step", "paper-step-uncertain", "paper-disturbance"}) {
    ReportCase rc;
    rc.scenario = scenario::embeddedScenario(name);
    scenario::Scenario& sc = rc.scenario;
    sc.run.duration = 20.0;
    if (reference) {
      sc.run.integrator.method = sim::IntegratorMethod::RungeKuttaMerson;
      sc.run.integrator.accuracy = 1e-12;
    }
    for (auto& joint : sc.disturbances.joints)
      for (auto& step : joint) step.law.start = 10.0;
    for (const char* c : {"fsmpid", "smpid", "fsmpid-literal"})
      rc.runs.push_back(scenario::runController(sc, control::controllerKindNamed(c).value()));
    cases.push_back(std::move(rc));
  }
  return cases;
}

// Within 1 % of each other (both 0 counts as equal).
void expectConverged(double a, double b, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 0.01 * std::max(std::abs(a), std::abs(b)))
      << what << ": " << a << " vs " << b;
}
void expectConverged(const std::optional<double>& a, const std::optional<double>& b,
                     const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) expectConverged(*a, *b, what);
}

TEST(ClaimsConvergence, VerdictsAndCitedMetricsAreThoseOfRkMersonAt1e12) {
  const std::vector<ReportCase> coarse_cases = paperCases(false), fine_cases = paperCases(true);
  ASSERT_EQ(coarse_cases.front().scenario.run.integrator.method, sim::IntegratorMethod::CPodes);
  ASSERT_EQ(coarse_cases.front().scenario.run.integrator.accuracy, 1e-10);
  const std::vector<study::AuditedRun> coarse = auditedRuns(coarse_cases),
                                       fine = auditedRuns(fine_cases);
  ASSERT_EQ(coarse.size(), 9u);
  ASSERT_EQ(fine.size(), coarse.size());
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    const sim::RunMetrics &a = coarse[i].metrics, &b = fine[i].metrics;
    const std::string run = coarse[i].case_name + " " + control::nameOf(coarse[i].controller);
    expectConverged(a.dV_rising_share, b.dV_rising_share, run + " dV_rising_share");
    expectConverged(a.dVM_rising_share, b.dVM_rising_share, run + " dVM_rising_share");
    expectConverged(a.recovery_time_s, b.recovery_time_s, run + " recovery_time_s");
    expectConverged(a.chattering, b.chattering, run + " chattering");
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
      const std::string joint = run + " joint " + std::to_string(j + 2);
      expectConverged(a.joints[j].overshoot_pct, b.joints[j].overshoot_pct, joint + " overshoot");
      // Cited as a number only from 1e-6 rad on (below it, as "below 1e-6 rad").
      const double ea = a.joints[j].steady_state_error_tail.value_or(0);
      const double eb = b.joints[j].steady_state_error_tail.value_or(0);
      EXPECT_EQ(ea < 1e-6, eb < 1e-6) << joint << ": " << ea << " vs " << eb;
      if (ea >= 1e-6) expectConverged(ea, eb, joint + " steady_state_error_tail");
      // The audit reads the end S only under a disturbance (elsewhere it is ~0, and noise).
      if (coarse[i].disturbed())
        expectConverged(coarse[i].final_S[j], fine[i].final_S[j], joint + " final S");
    }
  }
  const auto claims_coarse = study::auditClaims(coarse, {}),
             claims_fine = study::auditClaims(fine, {});
  ASSERT_EQ(claims_coarse.size(), 5u);  // every claim of the runs (no model evidence given)
  ASSERT_EQ(claims_fine.size(), claims_coarse.size());
  for (std::size_t k = 0; k < claims_coarse.size(); ++k) {
    std::cout << "[ claim ] " << toString(claims_coarse[k].verdict) << ": "
              << claims_coarse[k].evidence << "\n";
    EXPECT_EQ(claims_coarse[k].verdict, claims_fine[k].verdict)
        << claims_coarse[k].evidence << "\n vs " << claims_fine[k].evidence;
  }
  // The verdicts of the full report: zero error and the handling of uncertainty hold with
  // caveats; the Lyapunov claim fails on V's real rises; smoother, with a caveat; the literal
  // parameters, with a caveat.
  EXPECT_EQ(claims_coarse[0].verdict, study::Verdict::HoldsWithCaveat) << claims_coarse[0].evidence;
  EXPECT_EQ(claims_coarse[1].verdict, study::Verdict::HoldsWithCaveat) << claims_coarse[1].evidence;
  EXPECT_EQ(claims_coarse[2].verdict, study::Verdict::DoesNotHold) << claims_coarse[2].evidence;
  EXPECT_EQ(claims_coarse[3].verdict, study::Verdict::HoldsWithCaveat) << claims_coarse[3].evidence;
  EXPECT_EQ(claims_coarse[4].verdict, study::Verdict::HoldsWithCaveat) << claims_coarse[4].evidence;
}

}  // namespace
}  // namespace spacearm::report
