// What bounds a run: its step and wall-time limits, sample instants made as they are needed, and
// Simbody's own failures turned into a failed run instead of a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "control/ControllerFactory.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "sim/ControlledDrive.h"

namespace spacearm::sim {
namespace {

std::unique_ptr<control::Controller> pid() {
  control::ControllerSettings settings;
  settings.kind = control::ControllerKind::Pid;
  return control::makeController(
      settings, model::mapToDem(model::table4()),
      {control::StepReference{1.0, 0.0, 0.0}, control::StepReference{0.5, 0.0, 0.0}});
}

// 1e8 Hz over 1e4 s is 1e12 instants: none is held, each is k / rate, asked for in turn.
TEST(ControlledDrive, SampleInstantsAreMadeAsTheyAreNeeded) {
  const ControlledDrive drive(pid(), {}, SamplingSettings{1e8, 1e4});
  EXPECT_EQ(drive.nextBreakpoint(0), 1.0 / 1e8);
  EXPECT_EQ(drive.nextBreakpoint(0.5), 50000001.0 / 1e8);
  EXPECT_EQ(drive.nextBreakpoint(50000001.0 / 1e8), 50000002.0 / 1e8);
  // The last instant is the largest k / rate before the horizon; nothing follows it.
  const double last = (1e12 - 1) / 1e8;
  EXPECT_EQ(drive.nextBreakpoint(std::nextafter(last, 0.0)), last);
  EXPECT_TRUE(std::isinf(drive.nextBreakpoint(last)));
}

// Every instant k / rate for k = 1 .. 999 at 1 kHz, exactly, whatever the rounding of k * 1e-3.
TEST(ControlledDrive, SampleInstantsAreTheExactQuotients) {
  const ControlledDrive drive(pid(), {}, SamplingSettings{1000.0, 1.0});
  const std::vector<double> b = drive.breakpointsBefore(2.0);
  ASSERT_EQ(b.size(), 999u);
  for (std::size_t k = 0; k < b.size(); ++k) EXPECT_EQ(b[k], static_cast<double>(k + 1) / 1000.0);
}

scenario::Scenario shortStep() {
  scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  sc.run.duration = 2;
  return sc;
}

TEST(RunLimits, ARunOverItsStepLimitFailsWithTheReason) {
  scenario::Scenario sc = shortStep();
  sc.run.integrator.max_steps = 50;
  const auto run = scenario::runController(sc, control::ControllerKind::Fsmpid);
  EXPECT_FALSE(run.result.ok);
  EXPECT_NE(run.result.failure.find("after 50 integrator steps"), std::string::npos)
      << run.result.failure;
  EXPECT_LE(run.result.steps, 1050);  // control comes back every 1000 steps at most
}

TEST(RunLimits, ARunOverItsWallTimeFailsSoon) {
  scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  sc.run.duration = 1e4;  // hours of work
  sc.run.max_wall_seconds = 0.3;
  int calls = 0;
  sc.run.progress = [&](double t) {
    EXPECT_GT(t, 0);
    ++calls;
  };
  const auto started = std::chrono::steady_clock::now();
  const auto run = scenario::runController(sc, control::ControllerKind::Fsmpid);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_FALSE(run.result.ok);
  EXPECT_NE(run.result.failure.find("wall-time limit of 0.3 s"), std::string::npos)
      << run.result.failure;
  EXPECT_LT(wall, 5.0);  // a bound on the limit's reaction, not a timing of the code
  EXPECT_GE(calls, 1);   // progress reported on the way
  // The trace so far: from the start, short of the end.
  ASSERT_GE(run.result.trace.rowCount(), 1u);
  EXPECT_LT(run.result.trace.column("t").back(), sc.run.duration);
}

// Settings the loader refuses still never crash a run that is given them directly.
TEST(RunLimits, SimbodyRefusingTheSettingsIsAFailedRun) {
  for (double accuracy : {1.0, 1e300, 0.0, -1.0}) {
    scenario::Scenario sc = shortStep();
    sc.run.integrator.accuracy = accuracy;
    const auto run = scenario::runController(sc, control::ControllerKind::Pid);
    EXPECT_FALSE(run.result.ok) << accuracy;
    EXPECT_FALSE(run.result.failure.empty()) << accuracy;
  }
}

}  // namespace
}  // namespace spacearm::sim
