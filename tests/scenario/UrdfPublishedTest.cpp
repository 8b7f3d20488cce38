// URDFs as their description packages publish them (tests/scenario/urdf/): merged frames, tip,
// lock and bus, each checked against the same system written by hand in TOML, and run.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/ArmExpectations.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "scenario/UrdfArm.h"

namespace spacearm::scenario {
namespace {

const std::string kDir = std::string(SPACEARM_SOURCE_DIR) + "/tests/scenario/urdf/";

// Body for body, with names and limits.
void expectSameArm(const model::ManipulatorParameters& a, const model::ManipulatorParameters& b,
                   double tolerance) {
  expectSameBodies(a, b, tolerance);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.joint_names, b.joint_names);
  for (std::size_t i = 0; i < a.bodies.size() && i < b.bodies.size(); ++i)
    EXPECT_EQ(a.bodies[i].name, b.bodies[i].name) << "body " << i;
  ASSERT_EQ(a.joint_limits.size(), b.joint_limits.size());
  for (std::size_t k = 0; k < a.joint_limits.size(); ++k) {
    const model::JointLimits &x = a.joint_limits[k], &y = b.joint_limits[k];
    EXPECT_EQ(x.effort, y.effort) << k;
    EXPECT_EQ(x.lower, y.lower) << k;
    EXPECT_EQ(x.upper, y.upper) << k;
    EXPECT_EQ(x.velocity, y.velocity) << k;
  }
}

// The whole system's centre of mass at zero angles, from the base's: sum of m_i C_i.
Eigen::Vector3d systemCom(const model::ManipulatorParameters& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), at = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    if (i > 0) at += p.bodies[i - 1].R + p.bodies[i].L;
    c += p.bodies[i].mass * at;
  }
  return c / p.totalMass();
}

// The same open-loop run of the two scenarios: their joint angles agree.
void expectSameRun(const Scenario& a, const Scenario& b) {
  const sim::RunResult x = runScenario(a), y = runScenario(b);
  ASSERT_TRUE(x.ok) << x.failure;
  ASSERT_TRUE(y.ok) << y.failure;
  ASSERT_EQ(x.trace.rowCount(), y.trace.rowCount());
  EXPECT_GT(x.trace.rowCount(), 3u);
  for (int k = 0; k < a.system.armLinkCount(); ++k) {
    const std::string q = "q" + std::to_string(k + 2);
    const auto& qa = x.trace.column(q);
    const auto& qb = y.trace.column(q);
    for (std::size_t r = 0; r < qa.size(); ++r) EXPECT_NEAR(qa[r], qb[r], 1e-7) << q << " " << r;
    EXPECT_GT(std::abs(qa.back() - qa.front()), 0.0) << q;  // the run moves the arm
  }
}

std::string refusal(const std::string& file, const UrdfArmOptions& options) {
  try {
    loadUrdfArm(kDir + file, {}, options);
  } catch (const std::exception& e) {
    return std::string(e.what()).substr(kDir.size());
  }
  return "accepted";
}

TEST(UrdfPublished, Ur5LoadsAsExportedAndIsTheArmWrittenByHand) {
  const Scenario urdf = loadScenarioFile(kDir + "ur5-published.toml");
  const Scenario hand = loadScenarioFile(kDir + "ur5-by-hand.toml");
  expectSameArm(urdf.system, hand.system, 1e-9);
  // base_link is a frame: base_link_inertia's 4 kg is the base; base is kept as a point.
  EXPECT_NEAR(urdf.system.totalMass(), 4.0 + 3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879, 1e-12);
  const auto& base_points = urdf.system.bodies[0].points;
  ASSERT_EQ(base_points.size(), 3u);
  EXPECT_EQ(base_points[0].name, "base_link");
  const auto& tip_points = urdf.system.bodies[6].points;
  ASSERT_EQ(tip_points.size(), 3u);
  EXPECT_EQ(tip_points[2].name, "tool0");
  expectNear(tip_points[2].position, Eigen::Vector3d(0, 0.01525, 0), 1e-9, "tool0");
  expectNear(systemCom(urdf.system), systemCom(hand.system), 1e-9, "system COM");
  ASSERT_EQ(urdf.system.joint_limits.size(), 6u);
  EXPECT_EQ(*urdf.system.joint_limits[0].effort, 150.0);
  EXPECT_EQ(*urdf.system.joint_limits[5].effort, 28.0);
  EXPECT_EQ(*urdf.system.joint_limits[3].velocity, 3.15);
  expectSameRun(urdf, hand);
  // Without `tip`, tool0 still ends the one chain of frames after wrist 3: the same end effector.
  const model::ManipulatorParameters no_tip = loadUrdfArm(kDir + "ur5-published.urdf");
  expectSameArm(no_tip, hand.system, 1e-9);
}

TEST(UrdfPublished, IiwaWithAMasslessLink0IsMountedOnItsBus) {
  const Scenario urdf = loadScenarioFile(kDir + "iiwa-published.toml");
  const Scenario hand = loadScenarioFile(kDir + "iiwa-by-hand.toml");
  expectSameArm(urdf.system, hand.system, 1e-9);
  EXPECT_NEAR(urdf.system.totalMass(), 500 + 4 + 4 + 3 + 2.7 + 1.7 + 1.8 + 0.3, 1e-12);
  expectSameRun(urdf, hand);
  // Without a bus, the base has no mass: the message says to add one.
  EXPECT_EQ(refusal("iiwa-published.urdf", {}),
            "iiwa-published.urdf:9:7: link \"link_0\": the base has no mass (this link and those "
            "fixed to it are massless): mount it on the spacecraft with [system.bus] (its mass, "
            "inertia and this link's xyz, rpy on it), or give the link an <inertial> with a "
            "positive mass");
}

// Panda: masses of the URDF, summed by hand.
constexpr double kPandaArm = 2.9 + 2.74 + 2.74 + 2.38 + 2.38 + 2.74 + 1.55 + 0.54;
constexpr double kPandaHand = 0.73 + 0.015 + 0.015;

TEST(UrdfPublished, PandaNeedsItsFingersLockedOrATipBeforeThem) {
  EXPECT_EQ(
      refusal("panda-published.urdf", {}),
      "panda-published.urdf:124:3: link \"panda_hand\": the tree branches here on moving "
      "joints: \"panda_finger_joint1\" (to \"panda_leftfinger\"), \"panda_finger_joint2\" (to "
      "\"panda_rightfinger\"); the simulated arm is one chain: name its end with [system] "
      "tip = \"LINK\" (\"panda_leftfinger\", \"panda_rightfinger\") or hold a branch with "
      "[system] lock = [\"JOINT\", ...]");
  UrdfArmOptions one;
  one.lock = {"panda_finger_joint1"};
  EXPECT_EQ(refusal("panda-published.urdf", one),
            "panda-published.urdf:163:3: joint \"panda_finger_joint2\": type \"prismatic\" is not "
            "simulated (only revolute and continuous joints turn an arm link); hold it with "
            "[system] lock = [\"panda_finger_joint2\"] or end the chain before it with [system] "
            "tip = \"LINK\"");
  UrdfArmOptions tcp;
  tcp.tip = "panda_hand_tcp";
  EXPECT_EQ(refusal("panda-published.urdf", tcp),
            "panda-published.urdf:149:3: joint \"panda_finger_joint1\": moves (prismatic) but is "
            "off the chain from the base \"panda_link0\" to the tip \"panda_hand_tcp\"; hold it "
            "with [system] lock = [\"panda_finger_joint1\", ...] or choose another tip");
  tcp.lock = {"panda_finger_joint1", "panda_finger_joint2"};
  const model::ManipulatorParameters locked = loadUrdfArm(kDir + "panda-published.urdf", {}, tcp);
  UrdfArmOptions hand;
  hand.tip = "panda_hand";
  const model::ManipulatorParameters at_hand = loadUrdfArm(kDir + "panda-published.urdf", {}, hand);
  for (const auto* p : {&locked, &at_hand}) {
    ASSERT_EQ(p->armLinkCount(), 7);
    EXPECT_EQ(p->bodies[0].name, "panda_link0");  // the world and its floating joint are dropped
    EXPECT_NEAR(p->totalMass(), kPandaArm + kPandaHand, 1e-12);
    EXPECT_NEAR(p->bodies[7].mass, 0.54 + kPandaHand, 1e-12);
    EXPECT_EQ(p->joint_names.back(), "panda_joint7");
    EXPECT_EQ(*p->joint_limits[3].upper, -0.0698);
  }
  // The end effectors: the TCP 0.1034 m beyond the hand's frame, along z.
  const Eigen::Vector3d ee_tcp = locked.bodies[7].R, ee_hand = at_hand.bodies[7].R;
  expectNear(ee_tcp - ee_hand, Eigen::Vector3d(0, 0, 0.1034), 1e-12, "tcp - hand");
  // The hand's frame: link 7's origin + 0.107 along z; link 7's body COM (link 7, hand, fingers
  // at their zero) from it, by hand.
  const double m7 = 0.54 + kPandaHand;
  const Eigen::Vector3d com_from_link7 =
      (0.54 * Eigen::Vector3d(0.01, 0.01, 0.07) + 0.73 * Eigen::Vector3d(0, 0, 0.107 + 0.04) +
       0.03 * Eigen::Vector3d(0, 0, 0.107 + 0.0584 + 0.03)) /
      m7;
  expectNear(ee_hand, Eigen::Vector3d(0, 0, 0.107) - com_from_link7, 1e-12, "hand - C7");
}

// A lock may hold a joint at a value: one finger open by 0.04 m moves link 7's centre of mass by
// m_finger 0.04 / m_7 along the finger's axis (the hand's y, square to its z, the TCP's way).
TEST(UrdfPublished, ALockHoldsAJointAtTheValueGiven) {
  UrdfArmOptions shut, open;
  shut.tip = open.tip = "panda_hand_tcp";
  shut.lock = open.lock = {"panda_finger_joint1", "panda_finger_joint2"};
  open.lock_at["panda_finger_joint1"] = 0.04;
  const model::ManipulatorParameters a = loadUrdfArm(kDir + "panda-published.urdf", {}, shut);
  const model::ManipulatorParameters b = loadUrdfArm(kDir + "panda-published.urdf", {}, open);
  const double m7 = 0.54 + kPandaHand;
  // R: from the centre of mass to the end effector, which stays where it is.
  const Eigen::Vector3d shift = a.bodies[7].R - b.bodies[7].R;
  EXPECT_NEAR(shift.norm(), 0.015 * 0.04 / m7, 1e-12);
  EXPECT_NEAR(shift.z(), 0.0, 1e-12);
  EXPECT_NE(a.bodies[7].inertia, b.bodies[7].inertia);
  EXPECT_NEAR(b.totalMass(), a.totalMass(), 1e-12);
  // The same through the scenario's table form.
  const Scenario sc = parseScenario(
      "[system]\nurdf = \"" + kDir +
          "panda-published.urdf\"\ntip = \"panda_hand_tcp\"\nlock = { panda_finger_joint1 = "
          "0.04, panda_finger_joint2 = 0.0 }\n",
      "lock.toml");
  expectNear(sc.system.bodies[7].R, b.bodies[7].R, 1e-15, "table form");
}

TEST(UrdfPublished, LongContinuousArmWithAGazeboToolLink) {
  const std::string file = kDir + "long-continuous.urdf";
  const model::ManipulatorParameters no_tip = loadUrdfArm(file);
  UrdfArmOptions tip;
  tip.tip = "tool";
  const model::ManipulatorParameters at_tool = loadUrdfArm(file, {}, tip);
  ASSERT_EQ(no_tip.armLinkCount(), 10);
  for (std::size_t k = 0; k < 10; ++k) {
    const model::JointLimits& l = at_tool.joint_limits[k];
    EXPECT_FALSE(l.lower || l.upper) << k;  // continuous: no angle limits
    EXPECT_EQ(*l.effort, 40.0) << k;
    EXPECT_EQ(*l.velocity, 1.0) << k;
  }
  // The 1e-5 kg tool merges into the last link: its centre of mass moves by 1e-5 / 3 of the
  // 0.85 m between them, and without a tip that is the end effector.
  const double m = 3.0 + 1e-5;
  const double com_x = (3.0 * 0.75 + 1e-5 * 1.6) / m;  // from the last joint
  EXPECT_NEAR(no_tip.bodies[10].L.x(), com_x, 1e-12);
  expectNear(no_tip.bodies[10].R, Eigen::Vector3d::Zero(), 1e-12, "no tip: R");
  expectNear(at_tool.bodies[10].R, Eigen::Vector3d(1.6 - com_x, 0, 0), 1e-12, "tool: R");
  for (int i = 1; i < 10; ++i) {
    expectNear(at_tool.bodies[i].L, Eigen::Vector3d(0.75, 0, 0), 1e-12, "L");
    expectNear(at_tool.bodies[i].R, Eigen::Vector3d(0.75, 0, 0), 1e-12, "R");
    expectNear(at_tool.joint_axes[i], i % 2 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ(),
               1e-12, "axis");
  }
}

// `spacearm show` writes the merged arm as bodies with each joint's limits: it reads back the same
// (the limits of a continuous joint without its angle limits).
TEST(UrdfPublished, TheWrittenSystemKeepsTheLimits) {
  for (const char* file : {"ur5-published.toml", "iiwa-published.toml"}) {
    const Scenario sc = loadScenarioFile(kDir + file);
    const std::string text = resolvedScenarioToml(sc);
    EXPECT_NE(text.find("effort = "), std::string::npos) << file;
    const Scenario back = parseScenario(text, kDir + "written.toml");
    expectSameArm(back.system, sc.system, 0.0);
  }
  const Scenario sc = parseScenario("[system]\nurdf = \"long-continuous.urdf\"\ntip = \"tool\"\n",
                                    kDir + "long.toml");
  const std::string text = resolvedScenarioToml(sc);
  EXPECT_EQ(text.find("lower = "), std::string::npos);
  expectSameArm(parseScenario(text, kDir + "written.toml").system, sc.system, 0.0);
}

// A tip or a lock naming nothing is the scenario's mistake, at its key.
TEST(UrdfPublished, TipAndLockNamingNothingAreLocatedInTheScenario) {
  auto message = [](const std::string& text) {
    try {
      parseScenario(text, kDir + "t.toml");
    } catch (const ScenarioError& e) {
      return std::string(e.what()).substr(kDir.size());
    }
    return std::string("accepted");
  };
  const std::string head = "[system]\nurdf = \"ur5-published.urdf\"\n";
  EXPECT_EQ(message(head + "tip = \"tool9\"\n"),
            "t.toml:3:7: system.tip: no link \"tool9\" in the URDF file");
  EXPECT_EQ(message(head + "lock = [\"elbow\"]\n"),
            "t.toml:3:8: system.lock: no joint \"elbow\" in the URDF file");
  EXPECT_EQ(message("[system]\ntip = \"tool0\"\n"),
            "t.toml:2:7: system.tip: cuts a URDF tree into the arm: it needs `urdf` (the bodies "
            "of [[system.body]] are the chain already)");
  EXPECT_EQ(message(head + "[system.bus]\nmass = 10\n"),
            "t.toml:3:1: system.bus.inertia: the bus needs its inertia about its centre of mass "
            "(kg m^2, bus axes)");
}

}  // namespace
}  // namespace spacearm::scenario
