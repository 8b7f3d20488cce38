// A sweep's run: the plant drawn around the controller's model, the metrics in their columns.
#include <gtest/gtest.h>

#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "sweep/PlantDraws.h"
#include "sweep/SweepRun.h"

namespace spacearm::sweep {
namespace {

const char* kCase = R"(
duration = 0.5
output_interval = 0.05
controllers = ["open-loop", "pid"]
[integrator]
accuracy = 1e-8
[[reference]]
joint = 2
kind = "step"
value = 0.3
[estimate]
link_mass_scale = 1.5
[sweep]
runs = 4
spread = 0.1
)";

TEST(SweepRun, ThePlantIsDrawnAroundTheControllersModelWhichTheControllerKeeps) {
  const scenario::Scenario sc = scenario::parseScenario(kCase, "case.toml");
  ASSERT_TRUE(sc.sweep && sc.estimate);
  EXPECT_EQ(sweptControllers(sc), std::vector<std::string>{"pid"});
  const scenario::Scenario d = drawnScenario(sc, *sc.sweep, 2);
  ASSERT_TRUE(d.estimate);
  EXPECT_TRUE(model::sameSystem(*d.estimate, *sc.estimate));
  const PlantFactors f = drawFactors(runSeed(1, 2), 3, 0.1);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(d.system.bodies[i].mass, sc.estimate->bodies[i].mass * f.mass[i]);
}

TEST(SweepRun, TheRowHoldsTheRunsMetricsUnderTheirColumnNames) {
  const scenario::Scenario sc = scenario::parseScenario(kCase, "case.toml");
  const SweepColumns c = sweepColumns(sc, *sc.sweep);
  const RunRow row = runSweepRun(sc, *sc.sweep, c, "pid", 1, 0);
  ASSERT_TRUE(row.ok) << row.reason;
  EXPECT_EQ(row.seed, runSeed(1, 1));
  EXPECT_GT(row.steps, 0);
  const scenario::ControllerRun run =
      scenario::runController(drawnScenario(sc, *sc.sweep, 1), control::ControllerKind::Pid);
  ASSERT_TRUE(run.metrics);
  auto column = [&](const std::string& name) {
    const auto it = std::find(c.metrics.begin(), c.metrics.end(), name);
    EXPECT_NE(it, c.metrics.end()) << name;
    return row.metrics[it - c.metrics.begin()];
  };
  EXPECT_EQ(column("iae_2"), run.metrics->joints[0].iae);
  EXPECT_EQ(column("peak_torque_3"), run.metrics->joints[1].peak_torque);
  EXPECT_EQ(column("chattering"), run.metrics->chattering);
  EXPECT_EQ(column("recovery_time_s"), std::nullopt);  // no disturbance
}

TEST(SweepRun, AFailedRunIsARowWithItsReason) {
  scenario::Scenario sc = scenario::parseScenario(kCase, "case.toml");
  sc.run.integrator.max_steps = 3;
  const SweepColumns c = sweepColumns(sc, *sc.sweep);
  const RunRow row = runSweepRun(sc, *sc.sweep, c, "pid", 0, 0);
  EXPECT_FALSE(row.ok);
  EXPECT_NE(row.reason.find("max_steps"), std::string::npos) << row.reason;
  for (const auto& m : row.metrics) EXPECT_FALSE(m);
}

}  // namespace
}  // namespace spacearm::sweep
