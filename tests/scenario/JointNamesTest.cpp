// Joints called by name as well as by number, and joints that no reference names holding their
// starting angle (tests/arms/ur5-on-bus.urdf: shoulder_pan_joint .. wrist_3_joint).
#include <gtest/gtest.h>

#include <cmath>

#include "model/JointNames.h"
#include "scenario/ScenarioError.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::scenario {
namespace {

const std::string kArms = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/";
const std::string kFile = kArms + "case.toml";  // urdf = "..." is relative to it

// The UR5 on its bus at its working pose, under ctc (the exact model: joints decouple), 1 s.
std::string ur5(const std::string& references) {
  return "controllers = [\"ctc\"]\nduration = 1.0\noutput_interval = 0.01\n"
         "[system]\nurdf = \"ur5-on-bus.urdf\"\n"
         "[integrator]\nmethod = \"cpodes\"\naccuracy = 1e-8\n"
         "[initial]\nq = [0.0, -1.2, 1.0, -1.2, -1.57, 0.0]\n" +
         references;
}

TEST(JointNames, UrdfJointAndLinkNamesAndTheRobotsNameArrive) {
  const Scenario sc = parseScenario(ur5(""), kFile);
  const std::vector<std::string> joints = {"shoulder_pan_joint", "shoulder_lift_joint",
                                           "elbow_joint",        "wrist_1_joint",
                                           "wrist_2_joint",      "wrist_3_joint"};
  EXPECT_EQ(sc.system.joint_names, joints);
  EXPECT_EQ(sc.system.name, "ur5-on-bus");
  EXPECT_EQ(sc.system.bodies.front().name, "bus");
  EXPECT_EQ(model::jointTitle(sc.system, 1), "joint 3 (shoulder_lift_joint)");
  EXPECT_EQ(model::jointCell(sc.system, 0), "2 (shoulder_pan_joint)");
}

TEST(JointNames, AReferenceByNameIsTheReferenceByNumberAndRunsTheSameTrace) {
  const Scenario by_name =
      parseScenario(ur5("[[reference]]\njoint = \"shoulder_lift_joint\"\nvalue = -0.9\n"), kFile);
  const Scenario by_number = parseScenario(ur5("[[reference]]\njoint = 3\nvalue = -0.9\n"), kFile);
  EXPECT_EQ(resolvedScenarioToml(by_name), resolvedScenarioToml(by_number));
  const ControllerRun a = runController(by_name, control::ControllerKind::Ctc);
  const ControllerRun b = runController(by_number, control::ControllerKind::Ctc);
  ASSERT_TRUE(a.result.ok) << a.result.failure;
  EXPECT_EQ(a.result.trace.toCsv(), b.result.trace.toCsv());
}

// Only joint 3 is named: it steps from its starting -1.2 rad (the unsaid `initial`) to -0.9 rad;
// the other five hold their starting angles, so their hand-known error is 0 throughout.
TEST(JointNames, JointsNoReferenceNamesHoldTheirStartingAngles) {
  const Scenario sc = parseScenario(ur5("[[reference]]\njoint = 3\nvalue = -0.9\n"), kFile);
  const auto& step = std::get<control::StepReference>(sc.references[1].shape());
  EXPECT_EQ(step.initial, -1.2);
  const Eigen::VectorXd q0 = sc.initial.q;
  for (int k = 0; k < 6; ++k)
    if (k != 1) {
      EXPECT_EQ(sc.references[k].at(0.5).qd, q0[k]) << k;
    }
  const ControllerRun run = runController(sc, control::ControllerKind::Ctc);
  ASSERT_TRUE(run.result.ok) << run.result.failure;
  ASSERT_TRUE(run.metrics);
  // The stepped joint: its error starts at the step size 0.3 rad and decays with ctc's poles,
  // so over 1 s its IAE is a good part of 0.3 rad s; the others stay at 0 but for the
  // integrator's error (the old default, a step to 0, gave them 0.5-0.9 rad s).
  const double stepped = run.metrics->joints[1].iae;
  EXPECT_GT(stepped, 0.05 * 0.3);
  for (int k = 0; k < 6; ++k)
    if (k != 1) {
      EXPECT_LT(run.metrics->joints[k].iae, 1e-4 * stepped) << "joint " << k + 2;
    }
}

TEST(JointNames, AnUnknownNameIsLocatedAndTheNamesListed) {
  try {
    parseScenario(ur5("[[reference]]\njoint = \"shoulder_lift\"\nvalue = 1.0\n"), kFile);
    FAIL() << "an unknown joint name was read";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(kFile + ":12:"), std::string::npos) << m;
    EXPECT_NE(m.find("reference[0].joint"), std::string::npos) << m;
    EXPECT_NE(m.find("no joint is named \"shoulder_lift\""), std::string::npos) << m;
    EXPECT_NE(m.find("shoulder_pan_joint (2), shoulder_lift_joint (3), elbow_joint (4)"),
              std::string::npos)
        << m;
  }
}

TEST(JointNames, TomlBodiesNameTheirLinksAndJoints) {
  const Scenario sc = parseScenario(R"(
controllers = ["pid", "open-loop"]
[system]
name = "two-link"
[[system.body]]
name = "bus"
mass = 100.0
[[system.body]]
name = "upper"
joint_name = "shoulder"
R = [0.5, 0.0, 0.0]
[[system.body]]
name = "fore"
R = [0.5, 0.0, 0.0]
[[disturbance]]
joint = "fore"
value = 1.0
[[torque]]
joint = "shoulder"
)",
                                    "two.toml");
  EXPECT_EQ(sc.system.name, "two-link");
  EXPECT_EQ(sc.system.joint_names, (std::vector<std::string>{"shoulder", "fore"}));
  EXPECT_EQ(sc.system.bodies[1].name, "upper");
  ASSERT_EQ(sc.disturbances.joints[1].size(), 1u);
  EXPECT_EQ(sc.disturbances.joints[1][0].value, 1.0);
}

// show's output (with its comments on where the starts came from) reads back to the same case.
TEST(JointNames, ShowsResolvedReferencesReadBackTheSame) {
  const Scenario sc = parseScenario(
      ur5("[[reference]]\njoint = \"elbow_joint\"\nkind = \"sinusoid\"\namplitude = 0.1\n"), kFile);
  const std::string shown = resolvedScenarioToml(sc, /*say_origins=*/true);
  EXPECT_NE(shown.find("# No [[reference]] names this joint: it holds its angle at the start"),
            std::string::npos);
  EXPECT_NE(shown.find("# `offset` not given: the joint's angle at the start"), std::string::npos);
  EXPECT_NE(shown.find("joint = 4  # elbow_joint"), std::string::npos);
  const Scenario back = parseScenario(shown, "shown.toml");
  EXPECT_EQ(resolvedScenarioToml(back), resolvedScenarioToml(sc));
  EXPECT_EQ(back.system.joint_names, sc.system.joint_names);
  EXPECT_EQ(std::get<control::SinusoidReference>(back.references[2].shape()).offset, 1.0);
  EXPECT_EQ(back.references[0].at(0.3).qd, 0.0);
  EXPECT_EQ(back.references[1].at(0.3).qd, -1.2);
}

// The controller's model of a named arm keeps the names, and the resolved file reads back.
TEST(JointNames, AnEstimateOfANamedArmReadsBackTheSame) {
  const Scenario sc = parseScenario(ur5("[[reference]]\njoint = \"wrist_1_joint\"\nvalue = -1.0\n"
                                        "[estimate]\nlink_mass_scale = 0.8\n"),
                                    kFile);
  ASSERT_TRUE(sc.estimate);
  EXPECT_EQ(sc.estimate->joint_names, sc.system.joint_names);
  const std::string text = resolvedScenarioToml(sc);
  EXPECT_EQ(resolvedScenarioToml(parseScenario(text, "resolved.toml")), text);
}

}  // namespace
}  // namespace spacearm::scenario
