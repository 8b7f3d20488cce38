// URDF arms: Table 4 read back as the default system, frames, merges and end effectors against
// hand-derived values, and the scenario's `urdf` key.
#include "scenario/UrdfArm.h"

#include <gtest/gtest.h>

#include <random>

#include "model/DemDynamics.h"
#include "model/DemKinematics.h"
#include "model/DemParameters.h"
#include "scenario/ArmExpectations.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::scenario {
namespace {

const std::string kRobots = std::string(SPACEARM_SOURCE_DIR) + "/assets/robots/";

void expectSameParameters(const model::ManipulatorParameters& a,
                          const model::ManipulatorParameters& b, double tolerance) {
  expectSameBodies(a, b, tolerance);
}

// M' of the DEM (Eq. 11 of the parameters) at a pose: what the controllers' model rests on.
Eigen::MatrixXd demMassMatrix(const model::ManipulatorParameters& p, const Eigen::Matrix3d& R,
                              const Eigen::VectorXd& q) {
  const model::DemParameters dem = model::mapToDem(p);
  model::DemKinematics k(dem);
  model::computeKinematics(dem, R, q, Eigen::VectorXd::Zero(3 + q.size()), k);
  return model::massMatrix(dem, k);
}

void expectSameMassMatrices(const model::ManipulatorParameters& a,
                            const model::ManipulatorParameters& b) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    const Eigen::VectorXd q =
        Eigen::VectorXd::NullaryExpr(a.armLinkCount(), [&] { return 3 * u(rng); });
    expectNear(demMassMatrix(a, R, q), demMassMatrix(b, R, q), 1e-12, "M'");
  }
}

TEST(UrdfArm, TheTable4FileIsTable4Exactly) {
  const model::ManipulatorParameters p = loadUrdfArm(kRobots + "table4.urdf");
  expectSameParameters(p, model::table4(), 0.0);
  expectSameMassMatrices(p, model::table4());
}

// Table 4 again, written the hard way: the base as two fixed halves (2 kg at x = -0.1 with
// diag(0.2, 0.18, 0.18), and 2 kg at +0.1 in a frame turned 90 deg about z, its diag(0.18, 0.2,
// 0.18) the same tensor turned back): together 4 kg at 0 and 0.4 + 2 * 2 * 0.1^2 = 0.4 across
// x. Link 2's frame is the base's turned 90 deg about z (its x is the base's y, so the base's
// +x is its -y); link 3's is turned a further 90 deg about its x (its z is the base's x, its y
// the base's z: the joint axis).
const char* const kTurnedTable4 = R"(<?xml version="1.0"?>
<robot name="table4-turned">
  <link name="base_a">
    <inertial>
      <origin xyz="-0.1 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.18" iyz="0" izz="0.18"/>
    </inertial>
  </link>
  <joint name="split" type="fixed">
    <parent link="base_a"/><child link="base_b"/>
    <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="base_b">
    <inertial>
      <mass value="2"/>
      <inertia ixx="0.18" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.18"/>
    </inertial>
  </link>
  <joint name="J2" type="continuous">
    <parent link="base_b"/><child link="link2"/>
    <origin xyz="0 -0.4 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 -0.5 0" rpy="0.3 0.2 0.1"/>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="J3" type="continuous">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 -1 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.5"/>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="tip" type="fixed">
    <parent link="link3"/><child link="tool"/>
    <origin xyz="0 0 1"/>
  </joint>
  <link name="tool"/>
</robot>
)";

TEST(UrdfArm, Table4WithTurnedFramesAndASplitBase) {
  const model::ManipulatorParameters p = parseUrdfArm(kTurnedTable4, "turned.urdf");
  expectSameParameters(p, model::table4(), 1e-12);
  expectSameMassMatrices(p, model::table4());
}

// Rotated joint origins composed along the chain, a rotated inertial, a full tensor, a tip frame.
// Base 10 kg, diag(1, 2, 3), at the root's origin. J2 at (0.2, 0.3, 0), its frame turned by
// yaw 90 deg (Rz: x -> y, y -> -x); axis x there = (0, 1, 0). Link 2: 2 kg, centre at 0.4 along
// its x = (0.2, 0.7, 0); its inertial frame turned by pitch 90 deg then the link's yaw, so the
// tensor's axes x, y, z lie along the base's -z, -x, y: diag(0.1, 0.2, 0.3) -> diag(0.2, 0.3,
// 0.1). J3 at 0.8 along link 2's x = (0.2, 1.1, 0), its frame further turned by roll 90 deg
// (Rx: y -> z, z -> -y): in the base its x, y, z are y, z, x; axis z there = (1, 0, 0). Link 3:
// 1 kg, centre at 0.3 along its z = (0.5, 1.1, 0); its tensor [[0.5, 0.1, 0], [0.1, 0.4, 0],
// [0, 0, 0.3]] with x, y, z -> y, z, x: diag(0.3, 0.5, 0.4) with I_yz = 0.1. The tool frame 0.5
// along link 3's z = (0.7, 1.1, 0).
const char* const kTurnedArm = R"(<robot name="turned">
  <link name="base">
    <inertial>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial>
  </link>
  <joint name="J2" type="revolute">
    <parent link="base"/><child link="link2"/>
    <origin xyz="0.2 0.3 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/>
    </inertial>
  </link>
  <joint name="J3" type="continuous">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.8 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 2"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.3"/>
      <mass value="1"/>
      <inertia ixx="0.5" ixy="0.1" ixz="0" iyy="0.4" iyz="0" izz="0.3"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="link3"/><child link="tool"/>
    <origin xyz="0 0 0.5"/>
  </joint>
  <link name="tool"/>
</robot>
)";

TEST(UrdfArm, TurnedFramesAreExpressedInTheBaseOrientation) {
  const model::ManipulatorParameters p = parseUrdfArm(kTurnedArm, "turned.urdf");
  model::ManipulatorParameters expected;
  expected.bodies.resize(3);
  expected.bodies[0].mass = 10;
  expected.bodies[0].inertia = Eigen::Vector3d(1, 2, 3).asDiagonal();
  expected.bodies[0].R = Eigen::Vector3d(0.2, 0.3, 0);  // C1 = 0 -> J2
  expected.bodies[1].mass = 2;
  expected.bodies[1].inertia = Eigen::Vector3d(0.2, 0.3, 0.1).asDiagonal();
  expected.bodies[1].L = Eigen::Vector3d(0, 0.4, 0);  // J2 -> C2 = (0.2, 0.7, 0)
  expected.bodies[1].R = Eigen::Vector3d(0, 0.4, 0);  // C2 -> J3 = (0.2, 1.1, 0)
  expected.bodies[2].mass = 1;
  expected.bodies[2].inertia << 0.3, 0, 0, 0, 0.5, 0.1, 0, 0.1, 0.4;
  expected.bodies[2].L = Eigen::Vector3d(0.3, 0, 0);  // J3 -> C3 = (0.5, 1.1, 0)
  expected.bodies[2].R = Eigen::Vector3d(0.2, 0, 0);  // C3 -> the tool frame (0.7, 1.1, 0)
  expected.joint_axes = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  expectSameParameters(p, expected, 1e-12);
}

// Without a massless tip frame the end effector is the last link's centre of mass.
TEST(UrdfArm, WithoutATipFrameTheEndEffectorIsTheLastCentreOfMass) {
  std::string text = kTurnedArm;
  const std::size_t from = text.find("  <joint name=\"tool_mount\"");
  text.erase(from, text.find("</robot>") - from);
  const model::ManipulatorParameters p = parseUrdfArm(text, "no-tool.urdf");
  ASSERT_EQ(p.armLinkCount(), 2);
  EXPECT_EQ(p.bodies[2].R, Eigen::Vector3d::Zero());
  EXPECT_NEAR(p.bodies[2].L.x(), 0.3, 1e-12);
}

// A payload fixed to link 2 is merged into it. Link 2: 2 kg, centre 0.4 past J2 (at 0.5 on x),
// diag(0.01, 0.1, 0.1); the payload: 1 kg, 0.9 past J2, diag(0.02, 0.03, 0.04) in a frame turned
// 90 deg about z, so diag(0.03, 0.02, 0.04) in the base. Together: 3 kg, centre at
// (2 * 0.4 + 0.9) / 3 = 1.7 / 3 past J2; offsets d = -0.5 / 3 and 1 / 3 along x add
// 2 (0.5 / 3)^2 + (1 / 3)^2 = 1 / 6 across x: diag(0.04, 0.12 + 1 / 6, 0.14 + 1 / 6).
TEST(UrdfArm, AFixedLinkIsMergedIntoTheLinkBeforeIt) {
  const model::ManipulatorParameters p = parseUrdfArm(R"(<robot name="merge">
  <link name="base">
    <inertial><mass value="4"/><inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/></inertial>
  </link>
  <joint name="J2" type="continuous">
    <parent link="base"/><child link="link2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.4 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="payload_mount" type="fixed">
    <parent link="link2"/><child link="payload"/><origin xyz="0.9 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="payload">
    <inertial><mass value="1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial>
  </link>
</robot>)",
                                                      "merge.urdf");
  ASSERT_EQ(p.armLinkCount(), 1);
  EXPECT_DOUBLE_EQ(p.bodies[1].mass, 3.0);
  expectNear(p.bodies[1].L, Eigen::Vector3d(1.7 / 3, 0, 0), 1e-15, "L");
  expectNear(p.bodies[1].R, Eigen::Vector3d::Zero(), 0, "R");  // no tip frame: the centre
  Eigen::Matrix3d I = Eigen::Vector3d(0.04, 0.12 + 1.0 / 6, 0.14 + 1.0 / 6).asDiagonal();
  expectNear(p.bodies[1].inertia, I, 1e-15, "inertia");
  EXPECT_EQ(p.bodies[0].R, Eigen::Vector3d(0.5, 0, 0));
}

// The limit of arm links is the scenario's: the joint one past it is named.
TEST(UrdfArm, OneArmLinkMoreThanTheLimitIsLocatedAtItsJoint) {
  auto chain = [](int links) {
    std::string t =
        "<robot name=\"long\">\n<link name=\"l0\"><inertial><mass value=\"1\"/>"
        "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
        "</inertial></link>\n";
    for (int i = 1; i <= links; ++i) {
      const std::string a = std::to_string(i - 1), b = std::to_string(i);
      t += "<joint name=\"j" + b + "\" type=\"continuous\"><parent link=\"l" + a +
           "\"/><child link=\"l" + b + "\"/><origin xyz=\"1 0 0\"/></joint>\n<link name=\"l" + b +
           "\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
           "iyz=\"0\" izz=\"1\"/></inertial></link>\n";
    }
    return t + "</robot>\n";
  };
  UrdfArmLimits limits;
  limits.max_arm_links = 3;
  EXPECT_EQ(parseUrdfArm(chain(3), "long.urdf", limits).armLinkCount(), 3);
  try {
    parseUrdfArm(chain(4), "long.urdf", limits);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "long.urdf:9:1: joint \"j4\": at most 3 arm links (revolute and continuous joints): "
              "this is one more");
  }
}

// The message of a mistake in `text` (a URDF), or "" when it is accepted.
std::string refusal(const std::string& text) {
  try {
    parseUrdfArm(text, "x.urdf");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfArm, MistakesOfTheWholeTextAreLocated) {
  EXPECT_EQ(refusal("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n"),
            "x.urdf:3:9: not well-formed XML: Opening and ending tag mismatch: link line 2 and "
            "robot");
  EXPECT_EQ(refusal("<?xml version=\"1.0\"?>\n<arm/>\n"),
            "x.urdf:2:1: the root element must be <robot>");
  EXPECT_EQ(refusal(std::string("<robot name=\"x\"/>\0", 18)),
            "x.urdf: holds a NUL byte: not a URDF (XML) file");
  // urdfdom's own refusals: located at the element it names, else the file as a whole.
  EXPECT_EQ(refusal("<robot name=\"x\"><link name=\"a\"/>\n  <joint name=\"j\" type=\"revolute\">"
                    "<parent link=\"a\"/><child link=\"b\"/></joint><link name=\"b\"/></robot>"),
            "x.urdf:2:3: joint \"j\": urdfdom refuses it: Joint [j] is of type REVOLUTE but it "
            "does not specify limits; joint xml is not initialized correctly");
  EXPECT_EQ(refusal("<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/></robot>"),
            "x.urdf: urdfdom refuses it: Failed to find root link: Two root links found: [a] and "
            "[b]");
}

// The scenario's `urdf` key: relative to the scenario file; refused beside [[system.body]], and
// relative in an embedded scenario (it has no folder).
TEST(UrdfArmScenario, ThePathIsRelativeToTheScenarioFile) {
  const Scenario sc = parseScenario("[system]\nurdf = \"../robots/table4.urdf\"\n",
                                    std::string(SPACEARM_SOURCE_DIR) + "/assets/scenarios/t.toml");
  expectSameParameters(sc.system, model::table4(), 0.0);
  const Scenario embedded =
      parseScenario("[system]\nurdf = \"" + kRobots + "table4.urdf\"\n", "embedded:t");
  expectSameParameters(embedded.system, model::table4(), 0.0);
  try {
    parseScenario("[system]\nurdf = \"table4.urdf\"\n", "embedded:t");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "embedded:t:2:8: system.urdf: an embedded scenario names a shipped robot "
              "(../robots/servicing-arm-7.urdf, ../robots/servicing-arm.urdf, "
              "../robots/table4.urdf) or an absolute path (got \"table4.urdf\")");
  }
  // As shipped, assets/scenarios/ sits beside assets/robots/: the embedded robot.
  const Scenario shipped =
      parseScenario("[system]\nurdf = \"../robots/table4.urdf\"\n", "embedded:t");
  expectSameParameters(shipped.system, model::table4(), 0.0);
  ASSERT_TRUE(shipped.urdf.has_value());
  EXPECT_EQ(shipped.urdf->source, "embedded:robots/table4.urdf");
}

// The paper's step case on the Table 4 file runs exactly as on the built-in default.
// The controller's model from a URDF file too, scaled like any estimate; its file is kept for
// the report's hashes. Two models, or one of another size, are located errors.
TEST(UrdfArmScenario, TheEstimateCanBeAUrdfFile) {
  const std::string head = "controllers = [\"fsmpid\"]\n[estimate]\nurdf = \"" + kRobots;
  const Scenario sc = parseScenario(head + "table4.urdf\"\nlink_mass_scale = 1.5\n", "e.toml");
  ASSERT_TRUE(sc.estimate.has_value());
  ASSERT_TRUE(sc.estimate_urdf.has_value());
  EXPECT_EQ(sc.estimate_urdf->source, kRobots + "table4.urdf");
  EXPECT_FALSE(sc.urdf.has_value());  // the plant is the default, not read from a file
  const model::ManipulatorParameters t4 = model::table4();
  EXPECT_EQ(sc.estimate->bodies[0].mass, t4.bodies[0].mass);
  for (std::size_t i = 1; i < t4.bodies.size(); ++i)
    EXPECT_DOUBLE_EQ(sc.estimate->bodies[i].mass, 1.5 * t4.bodies[i].mass) << i;
  auto message = [&](const std::string& text) {
    try {
      parseScenario(text, "e.toml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(head + "table4.urdf\"\n[[estimate.body]]\nmass = 1.0\n"),
            "e.toml:3:8: estimate.urdf: the model is given twice: `urdf` and [[estimate.body]] "
            "together (keep one)");
  EXPECT_EQ(message(head + "servicing-arm.urdf\"\n"),
            "e.toml:3:8: estimate.urdf: must have as many arm links as the system (2, got 6)");
}

TEST(UrdfArmScenario, PaperStepOnTheTable4FileGivesTheDefaultTraces) {
  std::string text;
  for (const auto& e : embeddedScenarios())
    if (e.name == "paper-step") text = e.text;
  ASSERT_FALSE(text.empty());
  const Scenario builtin = parseScenario(text, "embedded:paper-step");
  const Scenario from_urdf = parseScenario(
      text + "\n[system]\nurdf = \"" + kRobots + "table4.urdf\"\n", "embedded:paper-step");
  ASSERT_EQ(builtin.controllers.size(), 5u);
  for (const control::ControllerKind kind : builtin.controllers) {
    const std::string controller = control::nameOf(kind);
    const ControllerRun a = runController(builtin, kind);
    const ControllerRun b = runController(from_urdf, kind);
    ASSERT_TRUE(a.result.ok) << controller << ": " << a.result.failure;
    ASSERT_TRUE(b.result.ok) << controller << ": " << b.result.failure;
    ASSERT_EQ(a.result.trace.columns(), b.result.trace.columns());
    ASSERT_EQ(a.result.trace.rowCount(), b.result.trace.rowCount());
    EXPECT_GT(a.result.trace.rowCount(), 1000u);
    for (const std::string& c : a.result.trace.columns())
      EXPECT_EQ(a.result.trace.column(c), b.result.trace.column(c)) << controller << " " << c;
  }
}

}  // namespace
}  // namespace spacearm::scenario
