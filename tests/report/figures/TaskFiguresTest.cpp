// The end-effector error figure of a task run, against hand-computed distances and rates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "report/figures/RunFigureTable.h"
#include "report/figures/RunFigures.h"

namespace spacearm::report {
namespace {

// The end effector moves along x; the desired point is 0.4 m off in y and 0.3 m in z (so 0.5 m
// away); the base turns at w = (0.6 t, 0, 0.8 t), so |w| = t.
sim::Trace taskTrace(bool with_rotation_column, double rotation_error) {
  std::vector<std::string> cols = {"t",      "ee_x",   "ee_y",     "ee_z",     "ee_d_x",
                                   "ee_d_y", "ee_d_z", "w_base_x", "w_base_y", "w_base_z"};
  if (with_rotation_column) cols.push_back("ee_rot_err");
  sim::Trace trace(cols);
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.1 * i;
    std::vector<double> row = {t, 1 + 0.3 * t, 0, 0, 1 + 0.3 * t, 0.4, 0.3, 0.6 * t, 0, 0.8 * t};
    if (with_rotation_column) row.push_back(rotation_error);
    trace.appendRow(row);
  }
  return trace;
}

RunInfo reachInfo() {
  RunInfo info;
  info.case_name = "reach";
  info.controller = "gjm-rmrc";
  return info;
}

TEST(EndEffectorErrorFigure, DrawsTheDistanceFromTheDesiredPointAndTheBaseRate) {
  const sim::Trace trace = taskTrace(false, 0);
  ASSERT_TRUE(hasFigure(RunFigure::EndEffectorError, trace, reachInfo()));
  const graphics::plot::Figure f = runFigure(RunFigure::EndEffectorError, trace, reachInfo());
  ASSERT_EQ(f.panels.size(), 2u);  // no orientation: position error and base rate
  const auto& error = f.panels[0].lines.at(0);
  const auto& rate = f.panels[1].lines.at(0);
  ASSERT_EQ(error.y.size(), trace.rowCount());
  for (std::size_t i = 0; i < trace.rowCount(); ++i) {
    EXPECT_NEAR(error.y[i], 0.5, 1e-15) << i;
    EXPECT_NEAR(rate.y[i], trace.column("t")[i], 1e-15) << i;
  }
  EXPECT_EQ(f.panels[0].y.label, "position error |x_d - x| (m)");
  EXPECT_EQ(f.panels[1].y.label, "base rate |\u03C9_b| (rad/s)");
  EXPECT_NE(f.title.find("reach, gjm-rmrc"), std::string::npos) << f.title;
}

TEST(EndEffectorErrorFigure, ShowsTheOrientationErrorOnlyWhenTheTaskSetsOne) {
  const graphics::plot::Figure with =
      runFigure(RunFigure::EndEffectorError, taskTrace(true, 0.25), reachInfo());
  ASSERT_EQ(with.panels.size(), 3u);
  EXPECT_EQ(with.panels[1].lines.at(0).y.front(), 0.25);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(runFigure(RunFigure::EndEffectorError, taskTrace(true, nan), reachInfo()).panels.size(),
            2u);
  // A task without an orientation writes 0 on every row.
  EXPECT_EQ(runFigure(RunFigure::EndEffectorError, taskTrace(true, 0), reachInfo()).panels.size(),
            2u);
}

TEST(EndEffectorErrorFigure, IsLeftOutOfARunWithoutATask) {
  sim::Trace joint_run({"t", "q2", "ee_x", "ee_y", "ee_z", "w_base_x", "w_base_y", "w_base_z"});
  joint_run.appendRow({0, 0, 1, 0, 0, 0, 0, 0});
  EXPECT_FALSE(hasFigure(RunFigure::EndEffectorError, joint_run, reachInfo()));
  EXPECT_EQ(missingColumns(RunFigure::EndEffectorError, joint_run).front(), "ee_d_x");
  EXPECT_THROW(runFigure(RunFigure::EndEffectorError, joint_run, reachInfo()),
               std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::report
