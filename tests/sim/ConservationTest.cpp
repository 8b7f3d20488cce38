// Conservation laws on the free-floating plant over 20 s: the centre of mass stays at the
// origin, angular momentum is constant, and with no torque so is the kinetic energy.
#include <gtest/gtest.h>

#include "sim/RunHelpers.h"

namespace spacearm::sim {
namespace {

// An upper bound on |L| for the run, so that "relative" means something when L(0) = 0:
// |L| <= sqrt(2 T J) with J = sum_i (tr(I_i)/2 + m_i rho^2) >= the inertia about any axis through
// C0, rho the reach (no point is farther from C0 than the sum of all link vectors).
double momentumScale(const scenario::Scenario& sc, const Trace& t) {
  double reach = 0, J = 0, T = 0;
  for (const auto& b : sc.system.bodies) reach += b.L.norm() + b.R.norm();
  for (const auto& b : sc.system.bodies) J += b.inertia.trace() / 2 + b.mass * reach * reach;
  for (double ke : t.column("ke")) T = std::max(T, ke);
  return std::sqrt(2 * T * J);
}

class ConservationCase : public ::testing::TestWithParam<const char*> {};

TEST_P(ConservationCase, FreeFloatingPlant) {
  const scenario::Scenario sc =
      testing::scenarioFile(std::string("open-loop-") + GetParam() + "-free-floating");
  const RunResult r = scenario::runScenario(sc);
  ASSERT_TRUE(r.ok) << r.failure;
  const Trace& t = r.trace;
  for (const char* c : {"com_x", "com_y", "com_z"}) EXPECT_LT(testing::maxAbs(t, c), 1e-9) << c;

  const Eigen::Vector3d L0(t.column("L_x")[0], t.column("L_y")[0], t.column("L_z")[0]);
  const double scale = std::max(L0.norm(), momentumScale(sc, t));
  ASSERT_GT(scale, 0.01);
  double dL = 0;
  for (std::size_t i = 0; i < t.rowCount(); ++i) {
    const Eigen::Vector3d L(t.column("L_x")[i], t.column("L_y")[i], t.column("L_z")[i]);
    dL = std::max(dL, (L - L0).norm());
  }
  EXPECT_LT(dL / scale, 1e-9);

  bool torque_free = true;
  for (const auto& p : sc.torques)
    torque_free = torque_free && p.steps.empty() && p.sinusoids.empty() && p.constant == 0;
  if (torque_free) {
    const double ke0 = t.column("ke")[0];
    ASSERT_GT(ke0, 0.01);
    double dT = 0;
    for (double ke : t.column("ke")) dT = std::max(dT, std::abs(ke - ke0));
    EXPECT_LT(dT / ke0, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ConservationCase,
                         ::testing::Values("sinusoid", "step", "coast", "tumble"));

// The energy check above must not pass by accident: torques do change the kinetic energy.
TEST(Conservation, TorquesChangeTheEnergy) {
  const RunResult r = scenario::runScenario(testing::scenarioFile("open-loop-step-free-floating"));
  ASSERT_TRUE(r.ok);
  EXPECT_GT(testing::maxAbs(r.trace, "ke"), 0.01);
}

}  // namespace
}  // namespace spacearm::sim
