// The integrator a file without method and accuracy gets, by kind of run, as the loader resolves
// it and `spacearm show` writes it; cpodes under sampled control.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::scenario {
namespace {

// A two-link user's case: the paper's arm (the default system), a step on joint 2.
const std::string kClosedLoop = R"(
duration = 2.0
controllers = ["fsmpid", "ctc"]
[[reference]]
joint = 2
kind = "step"
value = 0.5
)";

const std::string kOpenLoop = R"(
duration = 2.0
[[torque]]
joint = 2
constant = 0.1
)";

std::string shown(const Scenario& sc) {
  return resolvedScenarioToml(sc, /*say_origins=*/true);
}

TEST(IntegratorDefaults, AClosedLoopWithoutIntegratorGetsCpodesAt1e10Interpolated) {
  const Scenario sc = parseScenario(kClosedLoop, "user.toml");
  EXPECT_EQ(sc.integrator_origin, IntegratorOrigin::ClosedLoopDefault);
  EXPECT_EQ(sc.run.integrator.method, sim::IntegratorMethod::CPodes);
  EXPECT_EQ(sc.run.integrator.accuracy, 1e-10);
  EXPECT_EQ(sc.run.integrator.constraint_tolerance, 1e-12);
  EXPECT_TRUE(sc.run.integrator.interpolate_output);
  const std::string text = shown(sc);
  const auto at = text.find(
      "[integrator]\n# chosen (the file gives no method or accuracy): "
      "continuous closed loops are stiff");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_NE(text.find("method = \"cpodes\"\naccuracy = 1e-10\n", at), std::string::npos) << text;
  EXPECT_NE(text.find("interpolate_output = true", at), std::string::npos);
  // Read back, the written settings are the file's own: the same run, no comment.
  const Scenario back = parseScenario(text, "shown.toml");
  EXPECT_EQ(back.integrator_origin, IntegratorOrigin::Given);
  EXPECT_EQ(back.run.integrator.method, sim::IntegratorMethod::CPodes);
  EXPECT_EQ(back.run.integrator.accuracy, 1e-10);
  EXPECT_TRUE(back.run.integrator.interpolate_output);
  EXPECT_EQ(shown(back).find("# chosen"), std::string::npos);
}

TEST(IntegratorDefaults, AnOpenLoopRunGetsDop853At1e12WithLandedRows) {
  for (const std::string& text :
       {kOpenLoop, kClosedLoop + "[[torque]]\njoint = 2\nconstant = 0.1\n"}) {
    std::string file = text;
    if (text != kOpenLoop)  // the closed loops listed beside the open-loop run
      file.replace(file.find("[\"fsmpid\""), 1, "[\"open-loop\", ");
    const Scenario sc = parseScenario(file, "user.toml");
    EXPECT_EQ(sc.integrator_origin, IntegratorOrigin::OpenLoopDefault) << file;
    EXPECT_EQ(sc.run.integrator.method, sim::IntegratorMethod::Dop853);
    EXPECT_EQ(sc.run.integrator.accuracy, 1e-12);
    EXPECT_FALSE(sc.run.integrator.interpolate_output);
    EXPECT_NE(shown(sc).find("[integrator]\n# chosen (the file gives no method or accuracy): "
                             "open-loop runs are smooth, dop853 at 1e-12"),
              std::string::npos)
        << shown(sc);
    EXPECT_EQ(shown(sc).find("closed loops listed beside") != std::string::npos, text != kOpenLoop);
    EXPECT_NE(shown(sc).find("method = \"dop853\"\naccuracy = 1e-12\n"), std::string::npos);
  }
}

TEST(IntegratorDefaults, AGivenMethodOrAccuracyKeepsTheOtherDefaults) {
  const Scenario accuracy_only =
      parseScenario(kClosedLoop + "[integrator]\naccuracy = 1e-11\n", "user.toml");
  EXPECT_EQ(accuracy_only.integrator_origin, IntegratorOrigin::Given);
  EXPECT_EQ(accuracy_only.run.integrator.method, sim::IntegratorMethod::RungeKuttaMerson);
  EXPECT_EQ(accuracy_only.run.integrator.accuracy, 1e-11);
  EXPECT_FALSE(accuracy_only.run.integrator.interpolate_output);
  EXPECT_EQ(shown(accuracy_only).find("# chosen"), std::string::npos);
  // interpolate_output alone is not a choice of integrator: the closed-loop default, landed rows.
  const Scenario landed =
      parseScenario(kClosedLoop + "[integrator]\ninterpolate_output = false\n", "user.toml");
  EXPECT_EQ(landed.integrator_origin, IntegratorOrigin::ClosedLoopDefault);
  EXPECT_EQ(landed.run.integrator.method, sim::IntegratorMethod::CPodes);
  EXPECT_FALSE(landed.run.integrator.interpolate_output);
}

TEST(IntegratorDefaults, ThePaperFilesGiveTheirOwn) {
  for (const char* name : {"paper-step", "paper-pulse-uncertain", "spatial-arm-step"}) {
    const Scenario sc = embeddedScenario(name);
    EXPECT_EQ(sc.integrator_origin, IntegratorOrigin::Given) << name;
    EXPECT_EQ(sc.run.integrator.method, sim::IntegratorMethod::CPodes) << name;
  }
  for (const char* name : {"open-loop-sinusoid-free-floating", "open-loop-tumble-dem"}) {
    const Scenario sc = embeddedScenario(name);
    EXPECT_EQ(sc.integrator_origin, IntegratorOrigin::OpenLoopDefault) << name;
    EXPECT_EQ(sc.run.integrator.method, sim::IntegratorMethod::Dop853) << name;
    EXPECT_EQ(sc.run.integrator.accuracy, 1e-12) << name;
  }
}

TEST(IntegratorDefaults, SampledControlRunsOnRkMerson) {
  const std::string sampled = kClosedLoop + "[control]\nmode = \"sampled\"\nrate = 500.0\n";
  const Scenario chosen = parseScenario(sampled, "user.toml");
  EXPECT_EQ(chosen.integrator_origin, IntegratorOrigin::SampledDefault);
  EXPECT_EQ(chosen.run.integrator.method, sim::IntegratorMethod::RungeKuttaMerson);
  EXPECT_EQ(chosen.run.integrator.accuracy, 1e-10);
  EXPECT_TRUE(chosen.warnings.empty());
  // A file's cpodes: RK-Merson at its accuracy, with a warning at the method's line and column.
  const Scenario bdf =
      parseScenario(sampled + "[integrator]\nmethod = \"cpodes\"\naccuracy = 1e-10\n", "user.toml");
  EXPECT_EQ(bdf.integrator_origin, IntegratorOrigin::SampledInsteadOfBdf);
  EXPECT_EQ(bdf.run.integrator.method, sim::IntegratorMethod::RungeKuttaMerson);
  EXPECT_EQ(bdf.run.integrator.accuracy, 1e-10);
  ASSERT_EQ(bdf.warnings.size(), 1u);
  EXPECT_EQ(bdf.warnings[0].rfind("user.toml:12:10: integrator.method: \"cpodes\" would restart "
                                  "at every control sample (1000 of them)",
                                  0),
            0u)
      << bdf.warnings[0];
  EXPECT_NE(shown(bdf).find("# the file's cpodes would restart at every control sample"),
            std::string::npos);
  // Another method stays as given.
  const Scenario rk3 = parseScenario(sampled + "[integrator]\nmethod = \"rk3\"\n", "user.toml");
  EXPECT_EQ(rk3.run.integrator.method, sim::IntegratorMethod::RungeKutta3);
  EXPECT_TRUE(rk3.warnings.empty());
}

// Two metrics agree to `rtol` of the reference (absolutely where it is below 1e-9).
void expectClose(double ref, double got, double rtol, const std::string& what) {
  EXPECT_LE(std::abs(got - ref), rtol * std::max(std::abs(ref), 1e-9))
      << what << ": " << ref << " vs " << got;
}

// The paper's arm sampled at 1 kHz with cpodes in its file (run as RK-Merson at 1e-10), against
// the same case integrated again at RK-Merson 1e-12: the metrics agree far inside the closed
// loops' 1e-4 (docs/integrator.md; measured 1e-11).
TEST(IntegratorDefaults, ASampledRunAgreesWithRkMersonAt1e12) {
  std::string text;
  for (const auto& e : embeddedScenarios())
    if (e.name == "paper-step") text = e.text;
  text.replace(text.find("duration = 40.0"), 15, "duration = 3.0");
  text += "\n[control]\nmode = \"sampled\"\nrate = 1000.0\n";
  Scenario run = parseScenario(text, "sampled.toml");
  ASSERT_EQ(run.integrator_origin, IntegratorOrigin::SampledInsteadOfBdf);
  Scenario reference = run;
  reference.run.integrator.accuracy = 1e-12;
  reference.run.integrator.interpolate_output = false;
  for (const auto kind : {control::ControllerKind::Fsmpid, control::ControllerKind::Ctc}) {
    const ControllerRun a = runController(reference, kind), b = runController(run, kind);
    ASSERT_TRUE(a.metrics && b.metrics) << a.result.failure << b.result.failure;
    const std::string law = control::nameOf(kind);
    // A step at least per sample (3000): each held torque is landed on, not stepped across.
    EXPECT_GE(b.result.steps, 3000) << law;
    const double rtol = 1e-6;
    for (std::size_t k = 0; k < a.metrics->joints.size(); ++k) {
      const auto& ja = a.metrics->joints[k];
      const auto& jb = b.metrics->joints[k];
      const std::string j = law + " joint " + std::to_string(k + 2);
      expectClose(ja.iae, jb.iae, rtol, j + " iae");
      expectClose(ja.itae, jb.itae, rtol, j + " itae");
      expectClose(ja.peak_torque, jb.peak_torque, rtol, j + " peak torque");
      ASSERT_EQ(ja.overshoot_pct.has_value(), jb.overshoot_pct.has_value()) << j;
      if (ja.overshoot_pct)
        expectClose(*ja.overshoot_pct, *jb.overshoot_pct, rtol, j + " overshoot");
    }
    expectClose(a.metrics->effort, b.metrics->effort, rtol, law + " effort");
    expectClose(a.metrics->chattering, b.metrics->chattering, rtol, law + " chattering");
    expectClose(a.metrics->base_rotation_max, b.metrics->base_rotation_max, rtol,
                law + " base rotation");
  }
}

}  // namespace
}  // namespace spacearm::scenario
