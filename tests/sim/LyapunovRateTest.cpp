// The trace's dV and dVM are the time rates of its V and V_M: against central differences on a
// 1 ms trace of the paper's step case, with scheduled (fsmpid) and fixed (smpid) gains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "RunHelpers.h"

namespace spacearm::sim {
namespace {

constexpr double kRow = 1e-3;  // s

Trace fineTrace(const std::string& controller) {
  scenario::Scenario sc = testing::scenarioFile("paper-step");
  sc.run.duration = 3.0;
  sc.run.output_interval = kRow;
  sc.run.integrator.accuracy = 1e-12;
  const scenario::ControllerRun r =
      scenario::runController(sc, control::controllerKindNamed(controller).value());
  EXPECT_TRUE(r.result.ok) << r.result.failure;
  return r.result.trace;
}

// Rows i-1, i, i+1 on the same side of every kink of the rates: the scheduler's universe edges
// |e| = 1, |de| = 1 (its inputs are clamped there, so dK/dt jumps).
bool smoothAround(const Trace& tr, std::size_t i) {
  for (const char* stem : {"e", "de"})
    for (int j : {2, 3}) {
      const auto& x = tr.column(stem + std::to_string(j));
      const bool out = std::abs(x[i]) > 1;
      if ((std::abs(x[i - 1]) > 1) != out || (std::abs(x[i + 1]) > 1) != out) return false;
    }
  return true;
}

// The share of smooth rows where the rate column agrees with the central difference of f. The
// central difference's own error is h^2/6 f''' (+ O(h^4)); f''' is estimated from the rate
// column's second difference, so the bound is that term, doubled for the estimate's own error,
// plus 1e-7 of the largest rate for the integrator's error in V (accuracy 1e-12, and the rate is
// evaluated at the same states) and rounding (eps |f| / h ~ 1e-13).
double agreement(const Trace& tr, const std::string& f, const std::string& rate,
                 std::size_t& rows) {
  const auto &v = tr.column(f), &dv = tr.column(rate);
  double scale = 0;
  for (double x : dv) scale = std::max(scale, std::abs(x));
  std::size_t agree = 0;
  rows = 0;
  for (std::size_t i = 2; i + 2 < v.size(); ++i) {
    if (!smoothAround(tr, i)) continue;
    ++rows;
    const double central = (v[i + 1] - v[i - 1]) / (2 * kRow);
    const double third = std::abs(dv[i + 1] - 2 * dv[i] + dv[i - 1]) / (kRow * kRow);
    const double bound = 2 * kRow * kRow / 6 * third + 1e-7 * scale;
    if (std::abs(central - dv[i]) <= bound) ++agree;
  }
  return rows ? static_cast<double>(agree) / static_cast<double>(rows) : 0.0;
}

TEST(LyapunovRate, RatesAreTheDerivativesOfVAndVMAlongTheRun) {
  for (const char* controller : {"fsmpid", "smpid"}) {
    const Trace tr = fineTrace(controller);
    ASSERT_GT(tr.rowCount(), 2900u);
    // The gains move in the fsmpid run, so their rates matter there.
    const auto& kp = tr.column("Kp2");
    const double kp_range =
        *std::max_element(kp.begin(), kp.end()) - *std::min_element(kp.begin(), kp.end());
    if (std::string(controller) == "fsmpid")
      EXPECT_GT(kp_range, 1.0);
    else
      EXPECT_EQ(kp_range, 0.0);
    for (const auto& [f, rate] : {std::pair{"V", "dV"}, {"VM", "dVM"}}) {
      std::size_t rows = 0;
      const double share = agreement(tr, f, rate, rows);
      std::cout << "[ rate ] " << controller << " " << rate << ": " << share << " of " << rows
                << " smooth rows agree\n";
      EXPECT_GT(rows, 2500u) << controller << " " << rate;
      EXPECT_GE(share, 0.99) << controller << " " << rate;
    }
  }
}

}  // namespace
}  // namespace spacearm::sim
