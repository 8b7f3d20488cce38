// Closed-loop scenario files: the paper's cases as embedded, every control setting, and the
// located message of each closed-loop mistake.
#include <gtest/gtest.h>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::scenario {
namespace {

TEST(ClosedLoopScenario, PaperCasesAreEmbeddedAsTheReadingsSayThem) {
  const std::string all = "fsmpid, smpid, pid, ctc, fsmpid-literal";
  for (const char* name : {"paper-pulse", "paper-step", "paper-disturbance"}) {
    const Scenario sc = embeddedScenario(name);
    EXPECT_EQ(control::joinedNames(sc.controllers), all) << name;
    EXPECT_EQ(sc.run.duration, 40.0);
    EXPECT_FALSE(sc.estimate.has_value());
    EXPECT_FALSE(sc.sample_rate.has_value());
    ASSERT_EQ(sc.references.size(), 2u);
  }
  const Scenario pulse = embeddedScenario("paper-pulse");
  EXPECT_EQ(pulse.references[0].at(4.99).qd, 0.0);
  EXPECT_EQ(pulse.references[0].at(5.0).qd, 0.5);
  EXPECT_EQ(pulse.references[1].at(24.99).qd, 0.5);
  EXPECT_EQ(pulse.references[1].at(25.0).qd, 0.0);
  const Scenario step = embeddedScenario("paper-step");
  EXPECT_EQ(step.references[0].at(0).qd, 1.0);
  EXPECT_EQ(step.references[1].at(0).qd, 0.5);
  const Scenario dist = embeddedScenario("paper-disturbance");
  ASSERT_EQ(dist.disturbances.joints[0].size(), 1u);
  EXPECT_EQ(dist.disturbances.joints[0][0].law.start, 20.0);
  EXPECT_EQ(dist.disturbances.joints[1][0].value, 1.0);
}

// Base mass and inertia +20 %, link masses and inertias -20 %, on the controller's side only.
TEST(ClosedLoopScenario, UncertainVariantsScaleTheControllersTable4) {
  for (const char* name :
       {"paper-pulse-uncertain", "paper-step-uncertain", "paper-disturbance-uncertain"}) {
    const Scenario sc = embeddedScenario(name);
    ASSERT_TRUE(sc.estimate.has_value()) << name;
    EXPECT_DOUBLE_EQ(sc.estimate->bodies[0].mass, 4.8);
    EXPECT_DOUBLE_EQ(sc.estimate->bodies[0].inertia(2, 2), 0.48);
    EXPECT_DOUBLE_EQ(sc.estimate->bodies[1].mass, 0.8);
    EXPECT_DOUBLE_EQ(sc.estimate->bodies[2].inertia(0, 0), 0.08);
    EXPECT_EQ(sc.system.bodies[0].mass, 4.0);  // the plant keeps Table 4
    EXPECT_EQ(sc.estimate->bodies[1].L, sc.system.bodies[1].L);
  }
}

TEST(ClosedLoopScenario, EveryControlSettingIsRead) {
  const Scenario sc = parseScenario(R"(
controllers = ["smpid", "open-loop"]
[[reference]]
joint = 3
kind = "piecewise"
initial = 0.1
holds = [{ time = 1.0, value = 0.2 }, { time = 2.0, value = -0.3 }]
[[reference]]
joint = 2
kind = "sinusoid"
amplitude = 0.4
angular_frequency = 2.0
[control]
mode = "sampled"
rate = 500.0
k1 = 2.0
k2 = 0.3
delta = 0.02
robust_term = "sgn"
[control.gain_ranges]
KP_min = 1.0
KP_max = 3.0
[control.fuzzy]
clamp_to_universe = false
alpha_levels = [1.5, 2.5, 3.5]
KPN_rules = ["BBBBBBB", "BBBBBBB", "BBBBBBB", "BBBBBBB", "BBBBBBB", "BBBBBBB", "BBBBBBS"]
error = { sigma = 0.25, universe = [-2.0, 2.0] }
[control.smpid]
KPN = 0.25
[control.ctc]
omega = 3.0
[estimate]
link_mass_scale = 0.5
)",
                                    "s.toml");
  EXPECT_EQ(control::joinedNames(sc.controllers), "smpid, open-loop");
  EXPECT_EQ(sc.references[1].at(0.5).qd, 0.1);
  EXPECT_EQ(sc.references[1].at(2.5).qd, -0.3);
  EXPECT_NEAR(sc.references[0].at(0.25).qd, 0.4 * std::sin(0.5), 1e-15);
  EXPECT_EQ(*sc.sample_rate, 500.0);
  EXPECT_EQ(sc.control.sliding_mode.k1, 2.0);
  EXPECT_EQ(sc.control.sliding_mode.k2, 0.3);
  EXPECT_EQ(sc.control.sliding_mode.delta, 0.02);
  EXPECT_EQ(sc.control.sliding_mode.robust_term, control::RobustTerm::Sign);
  EXPECT_EQ(sc.control.fuzzy.ranges.KP_max, 3.0);
  EXPECT_EQ(sc.control.smpid.ranges.KP_min, 1.0);  // one set of ranges for every law
  EXPECT_FALSE(sc.control.fuzzy.clamp_to_universe);
  EXPECT_EQ(sc.control.fuzzy.alpha_levels[2], 3.5);
  EXPECT_EQ(sc.control.fuzzy.KPN_rules[6][6], control::GainTerm::Small);
  EXPECT_EQ(sc.control.fuzzy.KPN_rules[0][0], control::GainTerm::Big);
  EXPECT_EQ(sc.control.fuzzy.error.sigma, 0.25);
  EXPECT_EQ(sc.control.fuzzy.error.universe_max, 2.0);
  EXPECT_EQ(sc.control.smpid.normalized.KPN, 0.25);
  EXPECT_EQ(sc.control.ctc.omega, 3.0);
  EXPECT_EQ(sc.estimate->bodies[2].mass, 0.5);
}

struct BadInput {
  const char* toml;
  int line, column;
  const char* message;
};
class BadClosedLoopScenario : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadClosedLoopScenario, IsLocatedAndNamed) {
  const BadInput& b = GetParam();
  // Closed-loop keys are errors without a controller: the cases without a list get one, first.
  const bool listed = std::string(b.toml).rfind("controllers", 0) == 0;
  const std::string toml = listed ? b.toml : "controllers = [\"fsmpid\"]\n" + std::string(b.toml);
  const int line = listed ? b.line : b.line + 1;
  try {
    parseScenario(toml, "bad.toml");
    FAIL() << "no error for: " << b.toml;
  } catch (const ScenarioError& e) {
    const std::string where =
        "bad.toml:" + std::to_string(line) + ":" + std::to_string(b.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(where, 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadClosedLoopScenario,
    ::testing::Values(
        BadInput{"controllers = [\"pid\", \"lqr\"]\n", 1, 23,
                 "controllers[1]: unknown controller \"lqr\""},
        BadInput{"controllers = []\n", 1, 15, "controllers: must name at least one"},
        BadInput{"[[reference]]\njoint = 2\nkind = \"ramp\"\n", 3, 8,
                 "reference[0].kind: must be step, pulse, sinusoid, piecewise, quintic, trapezoid "
                 "or spline"},
        BadInput{"[[reference]]\njoint = 2\nkind = \"pulse\"\nstart = 5\nend = 4\n", 5, 7,
                 "reference[0].end: must be after start"},
        BadInput{"[[reference]]\njoint = 2\nvalue = 1\nwidth = 3\n", 4, 1,
                 "reference[0].width: unknown key"},
        BadInput{"[[disturbance]]\njoint = 4\n", 2, 9, "disturbance[0].joint: must be an active"},
        BadInput{"[control]\nrobust_term = \"tanh\"\n", 2, 15, "control.robust_term: must be"},
        BadInput{"[control]\nrate = 100\n", 2, 8, "control.rate: only applies with"},
        BadInput{"[control]\ndelta = 0\n", 2, 9, "control.delta: must be in [1e-09, 1000] (got 0)"},
        BadInput{"[control.fuzzy]\nalpha_rules = [\"1111111\", \"1111111\", \"1111111\", "
                 "\"1111111\", \"1111111\", \"1111111\", \"111x111\"]\n",
                 2, 15, "control.fuzzy.alpha_rules: row 7: 'x' is not one of 123"},
        BadInput{"[control.fuzzy]\nclamp_to_universe = 1\n", 2, 21,
                 "control.fuzzy.clamp_to_universe: must be true or false"},
        BadInput{"[control.gain_ranges]\nKD_min = 5\nKD_max = 3\n", 3, 10,
                 "control.gain_ranges.KD_max: must not be below KD_min"},
        BadInput{"[estimate]\nlink_mass_scale = -0.8\n", 2, 19,
                 "estimate.link_mass_scale: must be in [0.001, 1000] (got -0.8)"}));

}  // namespace
}  // namespace spacearm::scenario
