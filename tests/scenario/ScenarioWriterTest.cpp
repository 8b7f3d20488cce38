// The resolved scenario TOML: read back, it is the same case (same text again, same trace).
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::scenario {
namespace {

Scenario reread(const Scenario& sc) {
  return parseScenario(resolvedScenarioToml(sc), "resolved.toml");
}

// The traces of every controller of sc, on the scenario and on its resolved TOML read back.
void expectSameTraces(Scenario sc, double duration, double rtol) {
  sc.run.duration = duration;
  const Scenario back = reread(sc);
  for (const control::ControllerKind kind : sc.controllers) {
    const std::string controller = control::nameOf(kind);
    const sim::Trace a = runController(sc, kind).result.trace;
    const sim::Trace b = runController(back, kind).result.trace;
    ASSERT_EQ(a.columns(), b.columns()) << sc.name << " / " << controller;
    ASSERT_EQ(a.rowCount(), b.rowCount()) << sc.name << " / " << controller;
    ASSERT_GT(a.rowCount(), 10u);
    if (rtol == 0) {
      EXPECT_EQ(a.toCsv(), b.toCsv()) << sc.name << " / " << controller;
      continue;
    }
    for (const std::string& c : a.columns())
      for (std::size_t i = 0; i < a.rowCount(); ++i)
        ASSERT_NEAR(a.column(c)[i], b.column(c)[i], rtol * (1 + std::abs(a.column(c)[i])))
            << sc.name << " / " << controller << ": " << c << " row " << i;
  }
}

TEST(ScenarioWriter, EveryEmbeddedCaseReadsBackToTheSameText) {
  for (const auto& e : embeddedScenarios()) {
    const Scenario sc = embeddedScenario(e.name);
    const std::string text = resolvedScenarioToml(sc);
    EXPECT_EQ(resolvedScenarioToml(reread(sc)), text) << e.name;
    EXPECT_NE(text.find("name = \"" + e.name + "\""), std::string::npos);
  }
}

TEST(ScenarioWriter, TheResolvedPaperCasesRunTheSameTrace) {
  for (const char* name : {"paper-step", "paper-disturbance-uncertain"})
    expectSameTraces(embeddedScenario(name), 1.0, 0);
  expectSameTraces(embeddedScenario("open-loop-tumble-free-floating"), 1.0, 0);
}

// A case of a user's, every section away from its defaults: 3 links, an axis out of the plane,
// sampled control, an estimate, each kind of reference, disturbances, a tilted start.
constexpr const char* kEverything = R"(
name = "everything"
description = "a \"quoted\" description"
plant = "dem"
duration = 1.5
output_interval = 0.05
controllers = ["fsmpid", "smpid", "pid", "ctc", "fsmpid-literal"]
[integrator]
method = "rk-feldberg"
accuracy = 1e-9
max_steps = 500000
interpolate_output = true
[[system.body]]
mass = 40.0
inertia = [4.0, 5.0, 6.0, 0.1, 0.0, -0.2]
R = [0.3, 0.1, 0.0]
[[system.body]]
mass = 2.0
inertia = 0.2
L = [0.4, 0, 0]
R = [0.4, 0, 0]
[[system.body]]
mass = 1.5
inertia = [0.1, 0.15, 0.12]
L = [0.3, 0, 0]
R = [0.3, 0, 0.05]
axis = [0, 1, 1]
[[system.body]]
mass = 0.5
inertia = 0.05
L = [0.2, 0, 0]
R = [0.1, 0, 0]
[initial]
q = [0.1, -0.2, 0.3]
dq = [0.0, 0.05, 0.0]
base_attitude = [0.9950041652780258, 0.0, 0.09983341664682815, 0.0]
base_angular_velocity = [0.0, 0.0, 0.01]
[[reference]]
joint = 2
kind = "pulse"
start = 0.2
end = 1.0
amplitude = 0.3
[[reference]]
joint = 3
kind = "sinusoid"
amplitude = 0.2
angular_frequency = 2.0
phase = 0.5
offset = 0.1
[[reference]]
joint = 4
kind = "piecewise"
initial = 0.0
holds = [{ time = 0.3, value = 0.2 }, { time = 0.9, value = -0.1 }]
[[disturbance]]
joint = 3
start = 0.7
value = 0.3
[control]
mode = "sampled"
rate = 200.0
k1 = 1.5
k2 = 0.2
delta = 0.08
robust_term = "sgn"
[control.gain_ranges]
KP_min = 3.0
KP_max = 10.0
KD_min = 1.5
KD_max = 5.0
[control.fuzzy]
clamp_to_universe = false
small = 0.1
big = 0.9
alpha_levels = [1.5, 2.0, 2.5]
KPN_rules = ["BBBBBBB", "SBBBBBS", "SSBBBSS", "SSSBSSS", "SSBBBSS", "SBBBBBS", "SBBBBBS"]
[control.fuzzy.error]
sigma = 0.25
universe = [-1.2, 1.2]
[control.smpid]
KPN = 0.3
KDN = 0.6
alpha = 2.5
[control.pid]
KPN = 0.4
[control.ctc]
omega = 3.0
[control.literal]
lambda2 = 0.8
[estimate]
link_mass_scale = 0.9
base_inertia_scale = 1.1
[report]
title = "A \"quoted\" title"
figures_for = ["pid", "ctc"]
view = [30, 20]
)";

TEST(ScenarioWriter, AUsersCaseWithEverySectionReadsBackAndRunsTheSame) {
  const Scenario sc = parseScenario(kEverything, "everything.toml");
  const std::string text = resolvedScenarioToml(sc);
  // The values given, and defaults the file left out, written out.
  for (const char* line : {"plant = \"dem\"",
                           "method = \"rk-feldberg\"",
                           "accuracy = 1e-09",
                           "rate = 200.0",
                           "robust_term = \"sgn\"",
                           "KP_max = 10.0",
                           "clamp_to_universe = false",
                           "KPN_rules = [\"BBBBBBB\"",
                           "sigma = 0.25",
                           "sigma = 0.3",
                           "omega = 3.0",
                           "lambda2 = 0.8",
                           "lambda1 = 1e-06",
                           "kind = \"piecewise\"",
                           "[[estimate.body]]",
                           "constraint_tolerance = 1e-12",
                           "figures_for = [\"pid\", \"ctc\"]",
                           "view = [30.0, 20.0]",
                           "title = \"A \\\"quoted\\\" title\"",
                           "description = \"a \\\"quoted\\\" description\""})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  // The estimate is written resolved: its link masses are the plant's times 0.9.
  EXPECT_NE(text.find("mass = 1.8\n"), std::string::npos);
  // Prescribed torques have no effect without the open-loop run: not written.
  EXPECT_EQ(text.find("[[torque]]"), std::string::npos);
  EXPECT_EQ(resolvedScenarioToml(reread(sc)), text);
  // The out-of-plane axis is normalised when read, once: its written digits read back exactly.
  expectSameTraces(sc, 1.5, 0);
}

TEST(ScenarioWriter, AnOpenLoopCaseKeepsItsTorquesAndNoControl) {
  const Scenario sc = parseScenario(R"(
duration = 0.5
[[torque]]
joint = 3
constant = 0.1
steps = [{ value = 0.4, start = 0.2 }]
sinusoids = [{ amplitude = 0.5, angular_frequency = 1.3, phase = 0.25 }]
)",
                                    "open.toml");
  const std::string text = resolvedScenarioToml(sc);
  EXPECT_NE(text.find("controllers = [\"open-loop\"]"), std::string::npos);
  EXPECT_NE(text.find("steps = [{ value = 0.4, start = 0.2 }]"), std::string::npos) << text;
  EXPECT_EQ(text.find("[control]"), std::string::npos);
  EXPECT_EQ(text.find("[[reference]]"), std::string::npos);
  expectSameTraces(sc, 0.5, 0);
}

TEST(ScenarioWriter, TheRestToRestReferencesReadBackToTheSameRun) {
  // A quintic whose initial is the joint's start angle, a spline; then a trapezoid.
  const Scenario sc = parseScenario(R"(
controllers = ["ctc", "fsmpid"]
[initial]
q = [0.1, -0.2]
[[reference]]
joint = 2
kind = "quintic"
value = 0.6
start = 0.2
end = 0.9
[[reference]]
joint = 3
kind = "spline"
points = [[0.1, -0.2], [0.4, 0.3], [0.7, 0.1], [1.0, 0.25]]
)",
                                    "smooth.toml");
  const std::string text = resolvedScenarioToml(sc);
  for (const char* line : {"kind = \"quintic\"\ninitial = 0.1\nvalue = 0.6\nstart = 0.2\nend = 0.9",
                           "points = [[0.1, -0.2], [0.4, 0.3], [0.7, 0.1], [1.0, 0.25]]"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  EXPECT_EQ(resolvedScenarioToml(reread(sc)), text);
  expectSameTraces(sc, 1.2, 0);

  const Scenario trapezoid = parseScenario(R"(
controllers = ["pid"]
[[reference]]
joint = 3
kind = "trapezoid"
initial = 0.05
value = -0.4
start = 0.1
max_rate = 0.75
max_acceleration = 3.5
)",
                                           "trapezoid.toml");
  const std::string t = resolvedScenarioToml(trapezoid);
  EXPECT_NE(t.find("kind = \"trapezoid\"\ninitial = 0.05\nvalue = -0.4\nstart = 0.1\n"
                   "max_rate = 0.75\nmax_acceleration = 3.5\n"),
            std::string::npos)
      << t;
  EXPECT_EQ(resolvedScenarioToml(reread(trapezoid)), t);
  expectSameTraces(trapezoid, 1.0, 0);
}

}  // namespace
}  // namespace spacearm::scenario
