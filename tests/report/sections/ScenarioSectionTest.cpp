// The bodies and DEM tables of a page: the values simulated, without the round-off of frame
// changes.
#include "report/sections/ScenarioSection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "model/ManipulatorParameters.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::report {
namespace {

std::string cell(const TableView& table, int row, int column) {
  return table.rows.at(row).cells.at(column);
}

TEST(BodiesTable, ThePapersValuesAreShownAsWritten) {
  const TableView t = bodiesTable("Bodies", model::table4());
  EXPECT_EQ(cell(t, 0, 1), "4");
  EXPECT_EQ(cell(t, 0, 2), "(0.4, 0.4, 0.4, 0, 0, 0)");
  EXPECT_EQ(cell(t, 1, 2), "(0.1, 0.1, 0.1, 0, 0, 0)");
  EXPECT_EQ(cell(t, 1, 3), "(0.5, 0, 0)");
  EXPECT_EQ(cell(t, 1, 5), "(0, 0, 1)");
}

TEST(BodiesTable, RoundOffOfAFrameChangeIsNotShown) {
  model::ManipulatorParameters p = model::planarChain(2);
  // What a URDF's rotated inertia and summed origins leave: one ulp off 0.1, an off-diagonal
  // 2.9e-16 beside 1.35, an axis component of 2.2e-16.
  p.bodies[1].L = {0.09999999999999998, 0, 0};
  p.bodies[1].inertia << 0.0288, 0, 0, 0, 1.3477, -2.928546294356238e-16, 0, -2.928546294356238e-16,
      1.3477;
  p.bodies[2].R = {0.45, 1e-7, 0};  // small, but not round-off: kept
  p.joint_axes[1] = {1, 0, 2.220446049250313e-16};
  const TableView t = bodiesTable("Bodies", p);
  EXPECT_EQ(cell(t, 1, 3), "(0.1, 0, 0)");
  EXPECT_EQ(cell(t, 1, 2), "(0.0288, 1.3477, 1.3477, 0, 0, 0)");
  EXPECT_EQ(cell(t, 2, 4), "(0.45, 1e-07, 0)");
  EXPECT_EQ(cell(t, 2, 5), "(1, 0, 0)");
}

TEST(DemTable, TheDemOfThePapersSystemByHand) {
  // Eq. (11) on Table 4 (M = 4 + 1 + 1 = 6 kg): W_1 = R_1 m_1 / M = 1/3, m'_1 = m_1;
  // l_c2 = L_2 m_1 / M = 1/3, W_2 = l_c2 + R_2 (m_1 + m_2) / M = 0.75,
  // m'_2 = m_2 M^2 / (m_1 (m_1 + m_2)) = 1.8 (Table 5 prints 0.333, 0.333, 0.75, 1.8).
  const TableView t = demTable("DEM", model::table4());
  EXPECT_EQ(cell(t, 0, 1), "(0.3333333333, 0, 0)");
  EXPECT_EQ(cell(t, 0, 3), "4");
  EXPECT_EQ(cell(t, 1, 1), "(0.75, 0, 0)");
  EXPECT_EQ(cell(t, 1, 2), "(0.3333333333, 0, 0)");
  EXPECT_EQ(cell(t, 1, 3), "1.8");
}

// Gains given per joint show per joint in the control constants, beside the scalar rows; a case
// with one value for all (the paper's) has no per-joint row.
TEST(ScenarioSection, PerJointGainsShowPerJoint) {
  const scenario::Scenario sc = scenario::parseScenario(R"(
controllers = ["smpid", "ctc"]
[[reference]]
joint = 2
value = 0.5
[control]
k1 = [2.0, 0.5]
[control.ctc]
omega = [4.5, 3.25]
[control.smpid]
KPN = [0.25, 0.75]
)",
                                                        "per-joint.toml");
  const ScenarioSectionView v = scenarioSection(sc, "scenario.toml");
  const auto control = std::find_if(v.tables.begin(), v.tables.end(), [](const TableView& t) {
    return t.title == "Control constants";
  });
  ASSERT_NE(control, v.tables.end());
  std::map<std::string, std::string> values;
  for (const auto& r : control->rows) values[r.cells.at(0)] = r.cells.at(1);
  EXPECT_EQ(values["k1 per joint (joint 2 first)"], "2, 0.5");
  EXPECT_EQ(values["ctc: omega per joint (joint 2 first)"], "4.5, 3.25");
  EXPECT_EQ(values["smpid: K'_p, K'_d, alpha per joint (joint 2 first)"],
            "0.25, 0.5, 2; 0.75, 0.5, 2");
  const scenario::Scenario paper = scenario::embeddedScenario("paper-step");
  for (const auto& t : scenarioSection(paper, "scenario.toml").tables)
    for (const auto& r : t.rows)
      EXPECT_EQ(r.cells.at(0).find("per joint"), std::string::npos) << r.cells.at(0);
}

}  // namespace
}  // namespace spacearm::report
