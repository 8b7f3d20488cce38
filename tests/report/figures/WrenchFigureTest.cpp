// The external-wrench figure drawn from a trace's wrench columns.
#include <gtest/gtest.h>

#include "report/figures/RunFigureTable.h"
#include "report/figures/RunFigures.h"

namespace spacearm::report {
namespace {

// The wrench figure: a force and a torque panel for each body with wrench columns, x, y, z each.
TEST(ExternalWrenchFigure, DrawsEachBodysForceAndTorqueColumns) {
  std::vector<std::string> cols = {"t"};
  for (const char* c : {"F_base_x", "F_base_y", "F_base_z", "T_base_x", "T_base_y", "T_base_z"})
    cols.push_back(c);
  sim::Trace trace(cols);
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i;
    trace.appendRow({t, t < 0.5 ? 2.0 : 0.0, -1.0, 0.5, 0.0, 0.0, 0.3 * t});
  }
  RunInfo info;
  info.case_name = "pushed";
  info.controller = "pid";
  ASSERT_TRUE(hasFigure(RunFigure::ExternalWrench, trace, info));
  const graphics::plot::Figure f = runFigure(RunFigure::ExternalWrench, trace, info);
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].title, "force on the base, through its centre of mass");
  ASSERT_EQ(f.panels[0].lines.size(), 3u);
  EXPECT_EQ(f.panels[0].lines[0].y, trace.column("F_base_x"));
  EXPECT_EQ(f.panels[1].lines[2].y, trace.column("T_base_z"));
  EXPECT_EQ(f.panels[0].y.label, "force F (N)");
  EXPECT_EQ(f.panels[1].y.label, "torque T (N m)");
  const sim::Trace none(std::vector<std::string>{"t", "q2"});
  EXPECT_EQ(missingColumns(RunFigure::ExternalWrench, none), std::vector<std::string>{"F_ee_x"});
}

}  // namespace
}  // namespace spacearm::report
