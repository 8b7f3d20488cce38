// Disturbances: the time laws against their formulas, and external wrenches against the laws of
// motion of the whole system (the centre of mass moves as F / M says, the angular momentum about
// it changes by the wrench's angular impulse).
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "sim/ClosedLoopTrace.h"
#include "sim/Disturbance.h"

namespace spacearm::sim {
namespace {

TEST(Disturbance, StepIsOnFromItsStartUpToItsEnd) {
  DisturbanceTimeLaw law;
  law.start = 1.0;
  law.end = 2.5;
  EXPECT_EQ(law.factor(0.99, 0.5), 0.0);
  EXPECT_EQ(law.factor(1.0, 1.0), 1.0);
  EXPECT_EQ(law.factor(2.4, 1.0), 1.0);
  EXPECT_EQ(law.factor(2.5, 2.5), 0.0);  // right-open: off at its end
  JointDisturbance d{3.0, law};
  Disturbances ds;
  ds.joints = {{}, {d}};
  EXPECT_EQ(ds.switchTimes(), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(ds.onset(), 1.0);
  EXPECT_EQ(ds.jointTorques(2, 2.0, 1.0), Eigen::Vector2d(0, 3.0));
}

TEST(Disturbance, SinusoidCountsItsPhaseFromItsStart) {
  DisturbanceTimeLaw law;
  law.kind = DisturbanceTimeLaw::Kind::Sinusoid;
  law.start = 2.0;
  law.angular_frequency = 3.0;
  law.phase = 0.25;
  EXPECT_EQ(law.factor(1.9, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(law.factor(2.0, 2.0), std::sin(0.25));
  EXPECT_EQ(law.factor(2.7, 2.0), std::sin(3.0 * (2.7 - 2.0) + 0.25));
  EXPECT_TRUE(Disturbances{}.switchTimes().empty());
  EXPECT_TRUE(Disturbances{}.empty());
}

// A pid run of the Table 4 arm at rest, with the disturbances of `extra`, recorded every 1 ms.
RunResult disturbedRun(const std::string& extra, double duration) {
  const scenario::Scenario sc = scenario::parseScenario(
      "controllers = [\"pid\"]\nduration = " + std::to_string(duration) +
          "\noutput_interval = 0.001\n[integrator]\nmethod = \"rk-merson\"\naccuracy = 1e-12\n"
          "[[reference]]\njoint = 2\nvalue = 0.3\n" +
          extra,
      "disturbed.toml");
  return scenario::runController(sc, control::ControllerKind::Pid).result;
}

double totalMass() {
  return model::table4().totalMass();
}

// A constant force through the base's centre of mass from 1 s to 3 s: the system's centre of mass
// accelerates at F / M while it acts and coasts after, whatever the arm does (its torques are
// internal): c(5) = F / M (2^2 / 2 + 2 * 2) = 6 F / M.
TEST(Disturbance, ForceOnTheBaseMovesTheCentreOfMassAsFOverM) {
  const RunResult r = disturbedRun(
      "[[disturbance]]\non = \"base\"\nforce = [2.0, -1.0, 0.5]\nstart = 1.0\nend = 3.0\n", 5.0);
  ASSERT_TRUE(r.ok) << r.failure;
  const Eigen::Vector3d F(2.0, -1.0, 0.5);
  const Eigen::Vector3d expected = 6.0 * F / totalMass();
  const Trace& t = r.trace;
  const Eigen::Vector3d c(t.column("com_x").back(), t.column("com_y").back(),
                          t.column("com_z").back());
  EXPECT_LT((c - expected).norm(), 1e-8 * expected.norm()) << c.transpose();
  EXPECT_EQ(t.column("F_base_x")[2000], 2.0);  // on at t = 2 s
  EXPECT_EQ(t.column("F_base_x")[4000], 0.0);  // off after 3 s
}

// A pure torque on the base changes the angular momentum about the (unmoving) centre of mass by
// its impulse: 0.3 N m for 2 s is L_z = 0.6 N m s from then on.
TEST(Disturbance, TorqueOnTheBaseAddsItsImpulseToTheAngularMomentum) {
  const RunResult r =
      disturbedRun("[[disturbance]]\non = \"base\"\ntorque = [0.0, 0.0, 0.3]\nend = 2.0\n", 4.0);
  ASSERT_TRUE(r.ok) << r.failure;
  const Trace& t = r.trace;
  EXPECT_NEAR(t.column("L_z").back(), 0.6, 1e-9);
  EXPECT_NEAR(t.column("L_z")[1000], 0.3, 1e-9);
  EXPECT_LT(std::abs(t.column("com_x").back()), 1e-10);
}

// A force at the end effector: the centre of mass moves as for the base, and the angular
// momentum about it changes by the moment of the force about it, integrated along the run
// (trapezoids on the 1 ms record of the end effector and centre of mass).
TEST(Disturbance, ForceAtTheEndEffectorAddsItsMomentAboutTheCentreOfMass) {
  const RunResult r = disturbedRun(
      "[[disturbance]]\non = \"end-effector\"\nforce = [0.0, 0.8, 0.0]\nend = 2.0\n", 2.0);
  ASSERT_TRUE(r.ok) << r.failure;
  const Trace& t = r.trace;
  const Eigen::Vector3d F(0.0, 0.8, 0.0);
  EXPECT_NEAR(t.column("com_y").back(), 0.5 * 0.8 / totalMass() * 4.0, 1e-9);
  // dL_C/dt = (p_E - p_C) x F: the force's moment about the moving centre of mass.
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  const auto moment = [&](std::size_t i) {
    const Eigen::Vector3d arm(t.column("ee_x")[i] - t.column("com_x")[i],
                              t.column("ee_y")[i] - t.column("com_y")[i],
                              t.column("ee_z")[i] - t.column("com_z")[i]);
    return Eigen::Vector3d(arm.cross(F));
  };
  const auto& time = t.column("t");
  for (std::size_t i = 1; i < t.rowCount(); ++i)
    impulse += 0.5 * (time[i] - time[i - 1]) * (moment(i - 1) + moment(i));
  EXPECT_GT(std::abs(impulse.z()), 0.1);
  EXPECT_NEAR(t.column("L_z").back(), impulse.z(), 1e-6 * std::abs(impulse.z()));
}

// A sinusoid on a joint: the recorded disturbance column is the formula at every row.
TEST(Disturbance, SinusoidOnAJointIsRecordedAsItsFormula) {
  const RunResult r = disturbedRun(
      "[[disturbance]]\njoint = 3\nkind = \"sinusoid\"\namplitude = 0.5\nangular_frequency = "
      "4.0\nphase = 0.1\nstart = 0.5\nend = 1.5\n",
      2.0);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& time = r.trace.column("t");
  const auto& d = r.trace.column("dist3");
  for (std::size_t i = 0; i < time.size(); i += 37) {
    const double expected =
        time[i] >= 0.5 && time[i] < 1.5 ? 0.5 * std::sin(4.0 * (time[i] - 0.5) + 0.1) : 0.0;
    EXPECT_NEAR(d[i], expected, 1e-12) << time[i];
  }
  EXPECT_EQ(r.trace.column("dist2")[700], 0.0);
}

TEST(Disturbance, WrenchColumnsFollowTheBodiesThatHaveOne) {
  Disturbances ds;
  EXPECT_TRUE(wrenchColumns(ds).empty());
  WrenchDisturbance on_base;
  on_base.wrench.body = plant::WrenchBody::Base;
  ds.wrenches.push_back(on_base);
  EXPECT_EQ(wrenchColumns(ds), (std::vector<std::string>{"F_base_x", "F_base_y", "F_base_z",
                                                         "T_base_x", "T_base_y", "T_base_z"}));
}

}  // namespace
}  // namespace spacearm::sim
