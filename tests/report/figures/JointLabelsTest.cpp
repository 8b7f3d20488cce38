// Joints with names in the figures, the tables, metrics.json and trace-columns.json; without
// names, the paper's numbers alone.
#include <gtest/gtest.h>

#include "report/MetricsJson.h"
#include "report/TraceColumns.h"
#include "report/figures/RunFigures.h"
#include "report/sections/ScenarioSection.h"
#include "sim/ClosedLoopTrace.h"

namespace spacearm::report {
namespace {

// A closed-loop trace of two joints, 3 rows: e2 = 0.1 t, e3 = -0.2 t, S as e.
sim::Trace twoJointTrace() {
  sim::Trace trace(sim::closedLoopTraceColumns(2));
  const auto& c = trace.columns();
  for (int i = 0; i < 3; ++i) {
    std::vector<double> row(c.size(), 0.0);
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (c[j] == "t") row[j] = i;
      if (c[j] == "e2" || c[j] == "S2") row[j] = 0.1 * i;
      if (c[j] == "e3" || c[j] == "S3") row[j] = -0.2 * i;
    }
    trace.appendRow(row);
  }
  return trace;
}

TEST(JointLabels, PanelTitlesAndTheSLegendCarryTheJointsNames) {
  const sim::Trace trace = twoJointTrace();
  RunInfo info;
  info.controller = "fsmpid";
  info.joint_names = {"shoulder_pan_joint", "shoulder_lift_joint"};
  const graphics::plot::Figure error = runFigure(RunFigure::Error, trace, info);
  ASSERT_EQ(error.panels.size(), 2u);
  EXPECT_EQ(error.panels[0].title, "joint 2 (shoulder_pan_joint)");
  EXPECT_EQ(error.panels[1].title, "joint 3 (shoulder_lift_joint)");
  const graphics::plot::Figure s = runFigure(RunFigure::SlidingSurface, trace, info);
  ASSERT_EQ(s.panels.size(), 3u);
  EXPECT_EQ(s.panels[2].lines[1].name, "|S\u2083| shoulder_lift_joint");
  const std::vector<LabeledTrace> runs = {{"fsmpid", &trace}};
  EXPECT_EQ(comparisonFigure(runs, "e", "step", info.joint_names).panels[1].title,
            "joint 3 (shoulder_lift_joint)");
  // No names (the paper's arm), or a joint without one: the number alone.
  info.joint_names = {"", ""};
  EXPECT_EQ(runFigure(RunFigure::Error, trace, info).panels[1].title, "joint 3");
  EXPECT_EQ(comparisonFigure(runs, "e", "step").panels[0].title, "joint 2");
}

TEST(JointLabels, TablesMetricsAndTraceColumnsNameTheJoints) {
  model::ManipulatorParameters p = model::planarChain(2);
  p.bodies[0].name = "bus";
  p.bodies[2].name = "forearm";
  p.joint_names = {"shoulder", "elbow"};
  const TableView bodies = bodiesTable("Bodies", p);
  EXPECT_EQ(bodies.rows[0].cells[0], "1 (base: bus)");
  EXPECT_EQ(bodies.rows[1].cells[0], "2");
  EXPECT_EQ(bodies.rows[2].cells[0], "3 (forearm)");

  sim::RunMetrics m;
  m.joints.resize(2);
  const nlohmann::json named = metricsJson("c", "pid", true, "", m, p.joint_names);
  EXPECT_EQ(named["joints"]["3"]["name"], "elbow");
  EXPECT_FALSE(metricsJson("c", "pid", true, "", m)["joints"]["3"].contains("name"));

  const sim::Trace trace = twoJointTrace();
  ASSERT_TRUE(hasJointNames(p));
  const nlohmann::json columns = traceColumnsJson(trace.columns(), p);
  const nlohmann::json& elbow = columns["joints"][1];
  EXPECT_EQ(elbow["number"], 3);
  EXPECT_EQ(elbow["name"], "elbow");
  // Every closed-loop column of joint 3, in the trace's order, and none of joint 2's.
  EXPECT_EQ(elbow["columns"], nlohmann::json({"q3", "dq3", "tau3", "qd3", "e3", "de3", "S3", "Kp3",
                                              "Kd3", "Ki3", "u3", "dist3"}));
  EXPECT_FALSE(hasJointNames(model::planarChain(2)));
}

// Joint 2's columns must not take joint 12's (q12 ends in 2, after a digit).
TEST(JointLabels, TwoDigitJointsKeepTheirOwnColumns) {
  model::ManipulatorParameters p = model::planarChain(11);
  p.joint_names.assign(11, "");
  p.joint_names[0] = "first";
  p.joint_names[10] = "last";
  const nlohmann::json columns = traceColumnsJson({"t", "q2", "q12", "e2", "e12"}, p);
  EXPECT_EQ(columns["joints"][0]["columns"], nlohmann::json({"q2", "e2"}));
  EXPECT_EQ(columns["joints"][10]["columns"], nlohmann::json({"q12", "e12"}));
  EXPECT_EQ(columns["joints"][10]["number"], 12);
}

}  // namespace
}  // namespace spacearm::report
