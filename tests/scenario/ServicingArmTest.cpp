// The shipped 6-joint servicing arm (assets/robots/servicing-arm.urdf): what it reads as, and the
// paper's premise on it (free-floating system and DEM agree, momentum is conserved).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/UrdfArm.h"

namespace spacearm::scenario {
namespace {

const std::string kArm = std::string(SPACEARM_SOURCE_DIR) + "/assets/robots/servicing-arm.urdf";

TEST(ServicingArm, ReadsAsABusWithSixArmLinks) {
  const model::ManipulatorParameters p = loadUrdfArm(kArm);
  ASSERT_EQ(p.armLinkCount(), 6);
  const double masses[] = {503, 8, 16, 12, 5, 5, 6};  // the bus with its bracket, then the arm
  for (int i = 0; i <= 6; ++i) EXPECT_DOUBLE_EQ(p.bodies[i].mass, masses[i]) << i;
  // Shoulder yaw and pitch, elbow pitch, wrist roll-pitch-roll: the roll axes are the
  // forearm's x, reached through turned wrist frames.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int k = 0; k < 6; ++k) EXPECT_LT((p.joint_axes[k] - axes[k]).norm(), 1e-15) << k;
  // The upper arm's cylinder lies along x: its axial moment m r^2 / 2 is about x.
  EXPECT_NEAR(p.bodies[2].inertia(0, 0), 0.0288, 1e-15);
  EXPECT_NEAR(p.bodies[2].inertia(2, 2), 1.3477, 1e-15);
  // From J2 (shoulder pitch) to the tool frame: 1.0 + 0.9 + 0.15 + 0.15 + 0.2 = 2.4 m along x.
  Eigen::Vector3d reach = Eigen::Vector3d::Zero();
  for (int i = 2; i <= 6; ++i) reach += p.bodies[i].L + p.bodies[i].R;
  EXPECT_LT((reach - Eigen::Vector3d(2.4, 0, 0)).norm(), 1e-14);
}

// Sinusoidal torques on every joint for 3 s from a bent pose, on either plant.
Scenario openLoop(const std::string& plant) {
  std::string text = "plant = \"" + plant + "\"\nduration = 3.0\noutput_interval = 0.01\n" +
                     "[system]\nurdf = \"" + kArm + "\"\n" +
                     "[initial]\nq = [0.3, -0.4, 0.8, 0.2, -0.5, 0.1]\n" +
                     "dq = [0.05, 0.0, -0.05, 0.1, 0.0, 0.2]\n";
  const double amplitude[] = {6.0, 8.0, 4.0, 0.15, 0.2, 0.05};
  for (int k = 0; k < 6; ++k)
    text += "[[torque]]\njoint = " + std::to_string(k + 2) +
            "\nsinusoids = [{ amplitude = " + std::to_string(amplitude[k]) +
            ", angular_frequency = " + std::to_string(1.0 + 0.3 * k) +
            ", phase = " + std::to_string(0.2 * k) + " }]\n";
  return parseScenario(text, "servicing-arm-" + plant + ".toml");
}

double maxAbsDifference(const sim::Trace& a, const sim::Trace& b, const std::string& column) {
  double d = 0;
  for (std::size_t i = 0; i < a.rowCount(); ++i)
    d = std::max(d, std::abs(a.column(column)[i] - b.column(column)[i]));
  return d;
}

TEST(ServicingArm, FreeFloatingSystemAndItsDemAgree) {
  const sim::RunResult ff = runScenario(openLoop("free-floating"));
  const sim::RunResult dem = runScenario(openLoop("dem"));
  ASSERT_TRUE(ff.ok) << ff.failure;
  ASSERT_TRUE(dem.ok) << dem.failure;
  ASSERT_EQ(ff.trace.rowCount(), dem.trace.rowCount());
  EXPECT_DOUBLE_EQ(ff.trace.column("t").back(), 3.0);
  double motion = 0;  // the agreement means something only if the arm moved
  for (int k = 0; k < 6; ++k) {
    const std::string q = "q" + std::to_string(k + 2);
    EXPECT_LT(maxAbsDifference(ff.trace, dem.trace, q), 1e-8) << q;
    const auto& x = ff.trace.column(q);
    motion = std::max(motion, std::abs(x.back() - x.front()));
  }
  EXPECT_GT(motion, 0.3);
  for (const char* c : {"ee_x", "ee_y", "ee_z", "L_x", "L_y", "L_z"})
    EXPECT_LT(maxAbsDifference(ff.trace, dem.trace, c), 1e-8) << c;
}

// The arm's torques are internal: the centre of mass stays at the origin and the angular
// momentum about it keeps its initial value (not zero: the initial joint rates give it some).
TEST(ServicingArm, MomentumIsConservedOnTheFreeFloatingPlant) {
  const sim::RunResult r = runScenario(openLoop("free-floating"));
  ASSERT_TRUE(r.ok) << r.failure;
  const sim::Trace& t = r.trace;
  for (const char* c : {"com_x", "com_y", "com_z"})
    for (double x : t.column(c)) ASSERT_LT(std::abs(x), 1e-9) << c;
  const Eigen::Vector3d L0(t.column("L_x")[0], t.column("L_y")[0], t.column("L_z")[0]);
  ASSERT_GT(L0.norm(), 0.1);
  double dL = 0;
  for (std::size_t i = 0; i < t.rowCount(); ++i)
    dL = std::max(
        dL,
        (Eigen::Vector3d(t.column("L_x")[i], t.column("L_y")[i], t.column("L_z")[i]) - L0).norm());
  EXPECT_LT(dL / L0.norm(), 1e-9);
  // The torques did work: the kinetic energy changed.
  const auto& ke = t.column("ke");
  EXPECT_GT(std::abs(*std::max_element(ke.begin(), ke.end()) - ke.front()), 0.01 * ke.front());
}

// The shipped case loads, its arm from the file beside it (relative to the scenario).
TEST(ServicingArm, TheSpatialStepCaseLoads) {
  const Scenario sc = loadScenarioFile(std::string(SPACEARM_SOURCE_DIR) +
                                       "/assets/scenarios/spatial-arm-step.toml");
  EXPECT_EQ(sc.system.armLinkCount(), 6);
  EXPECT_EQ(control::joinedNames(sc.controllers), "fsmpid, smpid, pid, ctc");
  EXPECT_EQ(sc.system.bodies[2].mass, 16.0);
}

// Embedded, the case names its arm by the same relative path: the robot embedded beside it.
TEST(ServicingArm, TheEmbeddedCaseReadsTheEmbeddedRobot) {
  const Scenario embedded = embeddedScenario("spatial-arm-step");
  const Scenario file = loadScenarioFile(std::string(SPACEARM_SOURCE_DIR) +
                                         "/assets/scenarios/spatial-arm-step.toml");
  EXPECT_TRUE(model::sameSystem(embedded.system, file.system));
  EXPECT_TRUE(model::sameSystem(embedded.system, loadUrdfArm(kArm)));
}

TEST(ServicingArm, AnEmbeddedCaseNamingNoShippedRobotIsALocatedError) {
  const std::string text = "[system]\nurdf = \"../robots/none.urdf\"\n";
  try {
    parseScenario(text, "embedded:mine");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("../robots/servicing-arm.urdf"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spacearm::scenario
