// Which base a scenario's runs get (planar when nothing leaves the plane), and that the planar
// base makes the spatial base's run: the same trace within the integrator's accuracy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "plant/Plant.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "sim/Simulation.h"
#include "sim/TorqueProfile.h"

namespace spacearm::scenario {
namespace {

using plant::BaseMotion;

sim::WrenchDisturbance wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  sim::WrenchDisturbance w;
  w.wrench.force = force;
  w.wrench.torque = torque;
  w.law.start = 1;
  return w;
}

TEST(BaseMotion, PlanarWhileNothingLeavesThePlane) {
  const Scenario step = embeddedScenario("paper-step");
  EXPECT_EQ(baseMotionFor(step), BaseMotion::Planar);
  EXPECT_EQ(baseMotionFor(embeddedScenario("paper-disturbance")), BaseMotion::Planar);
  // A 3-D arm, a 3-D tumble of the paper's arm.
  EXPECT_EQ(baseMotionFor(embeddedScenario("spatial-arm-step")), BaseMotion::Spatial);
  EXPECT_EQ(baseMotionFor(embeddedScenario("open-loop-tumble-free-floating")), BaseMotion::Spatial);
  // A push in the plane and a torque about z keep it planar; a force along z or a torque about
  // x does not.
  Scenario pushed = step;
  pushed.disturbances.wrenches.push_back(
      wrench(Eigen::Vector3d(1, -2, 0), Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_EQ(baseMotionFor(pushed), BaseMotion::Planar);
  Scenario lifted = pushed;
  lifted.disturbances.wrenches.push_back(wrench(Eigen::Vector3d(0, 0, 1e-6), {0, 0, 0}));
  EXPECT_EQ(baseMotionFor(lifted), BaseMotion::Spatial);
  Scenario rolled = pushed;
  rolled.disturbances.wrenches.push_back(wrench({0, 0, 0}, Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_EQ(baseMotionFor(rolled), BaseMotion::Spatial);
  // A start turned or turning out of the plane.
  Scenario tilted = step;
  tilted.initial.base_attitude =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  EXPECT_EQ(baseMotionFor(tilted), BaseMotion::Spatial);
  Scenario spun = step;
  spun.initial.base_angular_velocity = Eigen::Vector3d(0, 0.01, 0.3);
  EXPECT_EQ(baseMotionFor(spun), BaseMotion::Spatial);
  spun.initial.base_angular_velocity = Eigen::Vector3d(0, 0, 0.3);
  EXPECT_EQ(baseMotionFor(spun), BaseMotion::Planar);
  // `spacearm show` says which.
  EXPECT_NE(resolvedScenarioToml(step, true).find("# The base moves in the xy-plane"),
            std::string::npos);
  EXPECT_NE(resolvedScenarioToml(tilted, true).find("# The base moves freely in space"),
            std::string::npos);
  EXPECT_EQ(resolvedScenarioToml(step).find("# The base moves"), std::string::npos);
}

// The paper's verification run (prescribed sinusoid torques, 20 s, DOP853 at 1e-12) on both
// bases, free-floating and DEM: the same joint angles, base yaw, end-effector path, momentum
// and energy, to the integrator's accuracy.
TEST(BaseMotion, ThePlanarBaseRunsTheSpatialBasesMotion) {
  for (const char* name : {"open-loop-sinusoid-free-floating", "open-loop-sinusoid-dem"}) {
    const Scenario sc = embeddedScenario(name);
    ASSERT_EQ(baseMotionFor(sc), BaseMotion::Planar);
    const auto drive = std::make_shared<sim::OpenLoopDrive>(sc.torques);
    const plant::Plant planar(sc.plant, sc.system, drive, BaseMotion::Planar);
    const plant::Plant spatial(sc.plant, sc.system, drive, BaseMotion::Spatial);
    const sim::RunResult a = sim::simulate(planar, sc.initial, sc.run);
    const sim::RunResult b = sim::simulate(spatial, sc.initial, sc.run);
    ASSERT_TRUE(a.ok && b.ok) << a.failure << b.failure;
    ASSERT_EQ(a.trace.rowCount(), b.trace.rowCount());
    double worst = 0;
    for (const char* c : {"q2", "q3", "base_yaw", "ee_x", "ee_y", "L_z", "ke"})
      for (std::size_t i = 0; i < a.trace.rowCount(); ++i)
        worst = std::max(worst, std::abs(a.trace.column(c)[i] - b.trace.column(c)[i]));
    EXPECT_LT(worst, 1e-9) << name;
    // Out of the plane the planar base is exactly still; the spatial one to rounding.
    for (const char* c : {"base_qx", "base_qy", "ee_z", "L_x", "L_y"})
      for (std::size_t i = 0; i < a.trace.rowCount(); ++i) {
        EXPECT_EQ(a.trace.column(c)[i], 0.0) << name << " " << c;
        EXPECT_LT(std::abs(b.trace.column(c)[i]), 1e-12) << name << " " << c;
      }
    // And in fewer steps' worth of work: no quaternion to integrate or project.
    EXPECT_LE(a.steps, b.steps + b.steps / 10) << name;
  }
}

}  // namespace
}  // namespace spacearm::scenario
