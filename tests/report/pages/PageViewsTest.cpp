// The page views: their numbers against values made independently of them, and their JSON
// against the pages' contract (Pages renders it).
#include "report/pages/PageViews.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/ControllerKind.h"
#include "report/pages/Pages.h"
#include "report/sections/ComparisonSection.h"
#include "report/sections/SectionParts.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::report {
namespace {

using control::ControllerKind;

scenario::ControllerRun runWith(ControllerKind kind, std::vector<double> peaks) {
  scenario::ControllerRun run;
  run.controller = kind;
  run.result.ok = true;
  sim::RunMetrics m;
  for (double p : peaks) {
    sim::JointMetrics j;
    j.peak_torque = p;
    j.iae = 0.1 * p;
    m.joints.push_back(j);
  }
  m.effort = 12.345;
  run.metrics = m;
  return run;
}

TEST(PageViews, WorstJointPeakTorqueIsTheLargestTorqueOfTheRunsTrace) {
  const scenario::Scenario sc = scenario::parseScenario(R"(
name = "views"
duration = 0.4
output_interval = 0.02
controllers = ["pid"]
[[reference]]
joint = 2
kind = "step"
value = 0.3
)",
                                                        "views.toml");
  const scenario::ControllerRun run = scenario::runController(sc, ControllerKind::Pid);
  ASSERT_TRUE(run.result.ok) << run.result.failure;
  ASSERT_TRUE(run.metrics);
  // The controller's torque columns of the record the metrics are made from.
  const sim::Trace& record =
      run.result.full_rate.rowCount() > 1 ? run.result.full_rate : run.result.trace;
  double peak = 0;
  for (std::size_t k = 0; k < run.metrics->joints.size(); ++k)
    for (double u : record.column("u" + jointKeys(run.metrics->joints.size())[k]))
      peak = std::max(peak, std::abs(u));
  ASSERT_GT(peak, 0);
  EXPECT_DOUBLE_EQ(worstJoint(run.metrics, "peak_torque"), peak);
  const IndexRunView row = indexRunView(run, run.metrics->joints.size());
  EXPECT_EQ(row.peak_torque, fixed(peak, 2));
  EXPECT_EQ(row.controller, "pid");
  EXPECT_EQ(row.iae.size(), run.metrics->joints.size());
}

TEST(PageViews, AJointTheRunHasNotIsADash) {
  const scenario::ControllerRun run = runWith(ControllerKind::Pid, {1.0, 4.5});
  EXPECT_TRUE(std::isnan(jointValue(run.metrics, 2, "iae")));
  const IndexRunView row = indexRunView(run, 3);
  EXPECT_EQ(row.iae, (std::vector<std::string>{"0.1000", "0.4500", "—"}));
  EXPECT_EQ(row.peak_torque, "4.50");
  EXPECT_EQ(row.overshoot, (std::vector<std::string>{"—", "—", "—"}));
}

TEST(PageViews, MetricTableHasEveryCatalogueEntryAndAFailedRunsFailure) {
  scenario::ControllerRun failed;
  failed.controller = ControllerKind::Smpid;
  failed.result.ok = false;
  failed.result.failure = "integrator stalled";
  const MetricTableView v = metricTableView(failed, model::table4());
  EXPECT_TRUE(v.joints.empty());
  ASSERT_FALSE(v.per_run.empty());
  EXPECT_EQ(v.per_run.back().name, "failure");
  EXPECT_EQ(v.per_run.back().value, "integrator stalled");
  for (const MetricRowView& r : v.per_joint) EXPECT_TRUE(r.values.empty());

  const MetricTableView ok =
      metricTableView(runWith(ControllerKind::Fsmpid, {2.0, 3.0}), model::table4());
  EXPECT_EQ(ok.joints, (std::vector<std::string>{"joint 2", "joint 3"}));
  model::ManipulatorParameters named = model::table4();
  named.joint_names = {"", "elbow"};  // one joint named, one not
  EXPECT_EQ(metricTableView(runWith(ControllerKind::Fsmpid, {2.0, 3.0}), named).joints,
            (std::vector<std::string>{"joint 2", "joint 3 (elbow)"}));
  const auto effort =
      std::find_if(ok.per_run.begin(), ok.per_run.end(),
                   [](const RunMetricRowView& r) { return r.name == "control effort"; });
  ASSERT_NE(effort, ok.per_run.end());
  EXPECT_EQ(effort->value, shortNumber(12.345));
  EXPECT_EQ(effort->unit, "N\u00b2 m\u00b2 s");
}

TEST(PageViews, ComparisonLeavesOutOpenLoopRunsAndFillsEveryColumn) {
  std::vector<ReportCase> cases(2);
  cases[0].scenario.name = "two-joints";
  cases[0].runs = {runWith(ControllerKind::OpenLoop, {}), runWith(ControllerKind::Pid, {1, 2})};
  cases[1].scenario.name = "three-joints";
  cases[1].runs = {runWith(ControllerKind::Fsmpid, {1, 2, 7}),
                   runWith(ControllerKind::Pid, {3, 1, 1})};
  const graphics::plot::Fonts fonts;
  const ComparisonView v = comparisonSection(cases, fonts, "unused", false);
  EXPECT_EQ(v.headers.size(), 2u + 2 * 3 + 6);
  ASSERT_EQ(v.rows.size(), 3u);
  for (const auto& cells : v.rows) EXPECT_EQ(cells.size(), v.headers.size());
  EXPECT_EQ(v.rows[0][0], "two-joints");
  EXPECT_EQ(v.rows[0][1], "pid");
  EXPECT_EQ(v.rows[0][4], "—");  // the case has no joint 4
  // Controllers in the order they first come (pid, in the first case), in every case.
  EXPECT_EQ(v.rows[1][1], "pid");
  EXPECT_EQ(v.rows[1][9], "3.00");  // the worst joint's peak torque
  EXPECT_EQ(v.rows[2][1], "fsmpid");
  EXPECT_EQ(v.rows[2][9], "7.00");
  EXPECT_TRUE(v.figures.empty());
  EXPECT_EQ(v.note, std::optional<std::string>(kNoFiguresHere));
}

TEST(PageViews, BeyondThreeJointsTheComparisonGivesEachRunsWorstJoint) {
  std::vector<ReportCase> cases(1);
  cases[0].scenario.name = "seven-joints";
  // IAE = peak / 10: the worst joint is the one with the largest peak torque.
  cases[0].runs = {runWith(ControllerKind::Pid, {1, 2, 9, 3, 1, 1, 1}),
                   runWith(ControllerKind::Ctc, {5, 1, 1, 1, 1, 1, 6})};
  const graphics::plot::Fonts fonts;
  const ComparisonView v = comparisonSection(cases, fonts, "unused", false);
  // case, controller, the two worst-joint columns, and the six run columns: 10 at any joint count.
  ASSERT_EQ(v.headers.size(), 10u);
  EXPECT_EQ(v.headers[2], "IAE, worst joint");
  ASSERT_EQ(v.rows.size(), 2u);
  EXPECT_EQ(v.rows[0][2], "0.9000, joint 4");  // the third joint is joint 4 in the paper's count
  EXPECT_EQ(v.rows[1][2], "0.6000, joint 8");
  EXPECT_EQ(v.rows[1][5], "6.00");  // peak torque
}

TEST(PageViews, BeyondThreeJointsTheIndexRowHasOneWorstCellAndTheMetricsARowPerJoint) {
  const scenario::ControllerRun run = runWith(ControllerKind::Pid, {1, 2, 9, 3});
  const IndexRunView row = indexRunView(run, 4);
  EXPECT_EQ(row.iae, (std::vector<std::string>{"0.9000, joint 4"}));
  EXPECT_EQ(row.overshoot, (std::vector<std::string>{"—"}));
  EXPECT_EQ(row.peak_torque, "9.00");
  // The run's verdict is on the row as for three joints or fewer.
  EXPECT_EQ(row.verdict, sim::verdictSummary(run.verdict));
  EXPECT_EQ(row.verdict_class, "run-" + sim::verdictKey(run.verdict.verdict));
  EXPECT_FALSE(row.verdict.empty());
  const MetricTableView t = metricTableView(run, model::ManipulatorParameters{});
  ASSERT_EQ(t.by_joint.size(), 4u);
  EXPECT_EQ(t.by_joint[2].joint, "joint 4");
  // The same cells as the metrics' rows, read the other way.
  ASSERT_EQ(t.by_joint[2].values.size(), t.per_joint.size());
  for (std::size_t m = 0; m < t.per_joint.size(); ++m)
    EXPECT_EQ(t.by_joint[2].values[m], t.per_joint[m].values[2]);
  // Up to three joints the joints stay columns.
  EXPECT_TRUE(
      metricTableView(runWith(ControllerKind::Pid, {1, 2, 3}), model::table4()).by_joint.empty());
  // And the page renders the rows, a joint's name at the start of each.
  CasePageView page;
  page.title = "t";
  page.index_page = "../index.html";
  page.case_name = "c";
  CaseRunView v;
  v.controller = "pid";
  v.trace_csv = "pid/trace.csv";
  v.metrics_json = "pid/metrics.json";
  v.metrics = t;
  page.runs.push_back(v);
  const std::string html = Pages().renderCase(toJson(page));
  EXPECT_NE(html.find("<tr><th scope=\"row\">joint 5</th>"), std::string::npos);
}

TEST(PageViews, CasePageJsonKeepsThePagesContract) {
  CasePageView page;
  page.title = "t";
  page.index_page = "../index.html";
  page.case_name = "c";
  CaseRunView run;
  run.controller = "pid";
  run.trace_csv = "pid/trace.csv";
  run.metrics_json = "pid/metrics.json";
  run.metrics = metricTableView(runWith(ControllerKind::Pid, {1.5}), model::table4());
  page.runs.push_back(run);
  page.comparison_note = "One run: there is nothing to compare it with.";
  const nlohmann::json j = toJson(page);
  EXPECT_FALSE(j.contains("frames"));
  EXPECT_FALSE(j.contains("page_notes"));
  EXPECT_TRUE(j["runs"][0]["failure"].is_null());
  const std::string html = Pages().renderCase(j);
  EXPECT_NE(html.find("One run: there is nothing to compare it with."), std::string::npos);
  EXPECT_NE(html.find("joint 2"), std::string::npos);
}

TEST(PageViews, AStudySystemsPictureLeadsItsSectionWithItsAltText) {
  IndexView v;
  v.kicker = "Study report";
  v.title = "arm";
  SystemSectionView with;
  with.name = "arm (2 active joints)";
  with.sources = {"the URDF arm.urdf"};
  with.tables = {{"Bodies", {"Body"}, {{{"1 (base)"}, std::nullopt}}}};
  with.cases = {{"step", "step/index.html", true}};
  FigureView picture;
  picture.src = "systems/step-picture.png";
  picture.alt = "The system of step at its initial pose, its bodies labelled: base (bus)";
  picture.width = 700;
  picture.height = 359;
  with.picture = picture;
  SystemSectionView without = with;
  without.picture.reset();
  without.name = "other (2 active joints)";
  v.study_systems = {with, without};
  const nlohmann::json j = toJson(v);
  EXPECT_TRUE(j["study_systems"]["systems"][0].contains("picture"));
  EXPECT_FALSE(j["study_systems"]["systems"][1].contains("picture"));
  const std::string html = Pages().renderIndex(j);
  const std::size_t img = html.find(
      "<img src=\"systems/step-picture.png\" alt=\"The system of step "
      "at its initial pose, its bodies labelled: base (bus)\"");
  ASSERT_NE(img, std::string::npos);
  // Under the first system's heading, before its tables; once: the second has none.
  EXPECT_LT(html.find("arm (2 active joints)"), img);
  EXPECT_LT(img, html.find("Bodies"));
  EXPECT_EQ(html.find("system-picture", img), std::string::npos);
  EXPECT_NE(html.find("width=\"700\" height=\"359\""), std::string::npos);
  // No view: the page has no scripts and says so.
  EXPECT_EQ(html.find("system-view"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("Self-contained page: no scripts, no remote resources."), std::string::npos);
}

// A picture's 3-D view: after the picture, hidden until its script shows it, its data in the
// page; the page loads three.js and the replay's script from js/ once, whatever the systems.
TEST(PageViews, AStudySystemsViewFollowsItsPictureWithItsData) {
  IndexView v;
  v.kicker = "Study report";
  v.title = "arm";
  SystemSectionView s;
  s.name = "arm (2 active joints)";
  s.sources = {"the URDF arm.urdf"};
  s.cases = {{"step", "step/index.html", true}};
  FigureView picture;
  picture.src = "systems/step-picture.png";
  picture.alt = "The system of step at its initial pose";
  s.picture = picture;
  s.view = scriptText({{"t", {0}}, {"note", "</script>"}});
  v.study_systems = {s, s};
  v.script_dir = "js/";
  const std::string html = Pages().renderIndex(toJson(v));
  const std::size_t img = html.find("<img src=\"systems/step-picture.png\"");
  const std::size_t view = html.find("<figure class=\"system-view\" hidden>", img);
  ASSERT_NE(view, std::string::npos);
  EXPECT_LT(view, html.find("arm (2 active joints)", img));  // before the second system
  EXPECT_NE(html.find("<script type=\"application/json\" class=\"system-view-data\">"
                      "{\"note\":\"\\u003c/script>\",\"t\":[0]}</script>",
                      view),
            std::string::npos);
  const std::size_t three = html.find("<script src=\"js/three.min.js\"></script>");
  ASSERT_NE(three, std::string::npos);
  EXPECT_EQ(html.find("three.min.js", three + 20), std::string::npos);  // once
  EXPECT_LT(three, html.find("<script src=\"js/replay.js\"></script>"));
  EXPECT_EQ(html.find("plots.js"), std::string::npos);
  EXPECT_EQ(html.find("no scripts"), std::string::npos);
  // A view that is not script text is refused by the page's contract.
  nlohmann::json j = toJson(v);
  j["study_systems"]["systems"][0]["view"] = "{\"a\":\"</script>\"}";
  EXPECT_THROW(Pages().renderIndex(j), PageError);
}

}  // namespace
}  // namespace spacearm::report
