// A study's title and its systems' mass properties, against values worked out by hand.
#include "report/sections/StudySystems.h"

#include <gtest/gtest.h>

namespace spacearm::report {
namespace {

ReportCase caseOf(const std::string& name, const model::ManipulatorParameters& p,
                  const std::string& urdf = "") {
  ReportCase c;
  c.scenario.name = name;
  c.scenario.system = p;
  if (!urdf.empty()) c.scenario.urdf = scenario::Scenario::SourceFile{"arm.urdf", urdf};
  return c;
}

TEST(StudySystems, UrdfRobotName) {
  EXPECT_EQ(urdfRobotName("<?xml version=\"1.0\"?>\n<robot name=\"ur5_on_bus\">"), "ur5_on_bus");
  EXPECT_EQ(urdfRobotName("<robot xmlns:x='u' name='snake'>"), "snake");
  EXPECT_EQ(urdfRobotName("<robot><link name=\"base\"/>"), "");  // the link's, not the robot's
  EXPECT_EQ(urdfRobotName("no robot here"), "");
}

TEST(StudySystems, TitleFromTheRobotsAndTheCases) {
  const model::ManipulatorParameters a = model::planarChain(2), b = model::planarChain(3);
  const std::vector<ReportCase> cases = {caseOf("ur5-step", a, "<robot name=\"ur5\">"),
                                         caseOf("chain-step", b),
                                         caseOf("ur5-push", a, "<robot name=\"ur5\">")};
  EXPECT_EQ(studyTitle(cases), "ur5: ur5-step, ur5-push; chain-step");
}

TEST(StudySystems, TheFirstTitleGivenWins) {
  std::vector<ReportCase> cases = {caseOf("one", model::planarChain(2)),
                                   caseOf("two", model::planarChain(2)),
                                   caseOf("three", model::planarChain(2))};
  cases[1].scenario.report.title = "Second's title";
  cases[2].scenario.report.title = "Third's title";
  EXPECT_EQ(studyTitle(cases), "Second's title");
}

TEST(StudySystems, MassPropertiesByHand) {
  // A 4 kg base at the origin and a 2 kg link whose centre is 2 m along x (R = L = 1 m): the
  // centre of mass at 2 * 2 / 6 = 0.666667 m; about it, I_yy = I_zz = 0.1 + 0.1 +
  // 4 (2/3)^2 + 2 (4/3)^2 = 5.533333, I_xx = 0.2 (both centres on the x axis).
  model::ManipulatorParameters p;
  p.bodies.resize(2);
  p.bodies[0].mass = 4;
  p.bodies[0].R = {1, 0, 0};
  p.bodies[1].mass = 2;
  p.bodies[1].L = {1, 0, 0};
  p.joint_axes = {{0, 0, 1}};
  const TableView t = massPropertiesTable(p);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].cells[1], "6");
  EXPECT_EQ(t.rows[1].cells[1], "(0.666667, 0, 0)");
  EXPECT_EQ(t.rows[2].cells[1], "(0.2, 5.53333, 5.53333, 0, 0, 0)");
  EXPECT_EQ(t.rows[3].cells[1], "2");
}

}  // namespace
}  // namespace spacearm::report
