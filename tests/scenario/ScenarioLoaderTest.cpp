// Scenario files: the values they set, and the located message for each kind of mistake.
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioWriter.h"

#include <gtest/gtest.h>

#include "scenario/EmbeddedScenarios.h"

namespace spacearm::scenario {
namespace {

TEST(ScenarioLoader, ReadsEveryField) {
  const Scenario sc = parseScenario(R"(
name = "demo"
plant = "dem"
duration = 3.5
output_interval = 0.05
[integrator]
method = "rk-feldberg"
accuracy = 1e-9
[[system.body]]
mass = 5.0
inertia = [0.5, 0.6, 0.7]
R = [0.4, 0, 0]
[[system.body]]
mass = 2.0
inertia = 0.2
L = [0.3, 0, 0]
R = [0.6, 0, 0]
axis = [0, 0, 2]
[initial]
q = [0.25]
dq = [-0.5]
base_angular_velocity = [0, 0, 0.1]
[[torque]]
joint = 2
constant = 0.1
steps = [{ value = 2.0, start = 1.0 }]
sinusoids = [{ amplitude = 0.3, angular_frequency = 2.0, phase = 0.5 }]
)",
                                    "demo.toml");
  EXPECT_EQ(sc.name, "demo");
  EXPECT_EQ(sc.plant, plant::PlantKind::Dem);
  EXPECT_EQ(sc.run.duration, 3.5);
  EXPECT_EQ(sc.run.output_interval, 0.05);
  EXPECT_EQ(sc.run.integrator.method, sim::IntegratorMethod::RungeKuttaFeldberg);
  EXPECT_EQ(sc.run.integrator.accuracy, 1e-9);
  ASSERT_EQ(sc.system.bodies.size(), 2u);
  EXPECT_EQ(sc.system.bodies[0].inertia(1, 1), 0.6);
  EXPECT_EQ(sc.system.bodies[1].inertia(0, 0), 0.2);
  EXPECT_EQ(sc.system.joint_axes[0], Eigen::Vector3d::UnitZ());  // normalized
  EXPECT_EQ(sc.initial.q(0), 0.25);
  EXPECT_EQ(sc.initial.base_angular_velocity.z(), 0.1);
  ASSERT_EQ(sc.torques.size(), 1u);
  // 0.1 + 2 (step on at epoch 1) + 0.3 sin(2*1 + 0.5)
  EXPECT_DOUBLE_EQ(sc.torques[0].at(1.0, 1.0), 2.1 + 0.3 * std::sin(2.5));
  EXPECT_DOUBLE_EQ(sc.torques[0].at(1.0, 0.99), 0.1 + 0.3 * std::sin(2.5));
}

TEST(ScenarioLoader, DefaultsAreTable4AndTheFileStem) {
  const Scenario sc = parseScenario("", "some/dir/my-case.toml");
  EXPECT_EQ(sc.name, "my-case");
  EXPECT_EQ(sc.system.bodies.size(), 3u);
  EXPECT_EQ(sc.system.bodies[0].mass, 4.0);
  EXPECT_EQ(sc.run.duration, 20.0);
  EXPECT_EQ(sc.run.output_interval, 0.01);
}

struct BadInput {
  const char* what;
  const char* toml;
  int line, column;
  const char* message;  // expected text after "bad.toml:LINE:COLUMN: "
};

class BadScenario : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadScenario, IsLocatedAndNamed) {
  const BadInput& b = GetParam();
  try {
    parseScenario(b.toml, "bad.toml");
    FAIL() << b.what << ": no error";
  } catch (const ScenarioError& e) {
    const std::string where =
        "bad.toml:" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(where, 0), 0u) << b.what << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos)
        << b.what << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadScenario,
    ::testing::Values(
        BadInput{"unknown key", "duration = 1.0\ndurration = 2.0\n", 2, 1,
                 "durration: unknown key"},
        BadInput{"unknown nested key", "[initial]\nq = [0, 0]\nqq = 1\n", 3, 1,
                 "initial.qq: unknown key"},
        BadInput{"wrong type", "duration = \"long\"\n", 1, 12,
                 "duration: must be a number, not a string"},
        BadInput{"non-positive duration", "duration = -1\n", 1, 12,
                 "duration: must be in (0, 100000] s (got -1)"},
        BadInput{"zero output interval", "output_interval = 0\n", 1, 19,
                 "output_interval: must be in [1e-06, 100000] s (got 0)"},
        BadInput{"negative mass",
                 "[[system.body]]\nmass = 4.0\n[[system.body]]\nmass = -1.0\nL = [0.5, 0, 0]\n", 4,
                 8, "system.body[1].mass: must be in (0, 1e+09] kg (got -1)"},
        BadInput{"zero mass", "[[system.body]]\nmass = 0\n[[system.body]]\n", 2, 8,
                 "system.body[0].mass: must be in (0, 1e+09] kg (got 0)"},
        BadInput{"negative inertia", "[[system.body]]\ninertia = -0.4\n[[system.body]]\n", 2, 11,
                 "system.body[0].inertia: must be in (0, 1e+12] kg m^2 (got -0.4)"},
        BadInput{"impossible inertia",
                 "[[system.body]]\n[[system.body]]\ninertia = [0.1, 0.1, 0.5]\n", 3, 11,
                 "system.body[1].inertia: inertia violates the triangle inequality"},
        BadInput{"wrong vector length", "[[system.body]]\nR = [0.5, 0]\n[[system.body]]\n", 2, 5,
                 "system.body[0].R: must have 3 entries (got 2)"},
        BadInput{"zero axis", "[[system.body]]\n[[system.body]]\naxis = [0, 0, 0]\n", 3, 8,
                 "system.body[1].axis: must not be the zero vector"},
        BadInput{"too few bodies", "[[system.body]]\nmass = 1\n", 1, 1,
                 "system.body: needs the base and at least one arm link"},
        BadInput{"bad plant", "plant = \"rigid\"\n", 1, 9,
                 "plant: must be \"free-floating\" or \"dem\""},
        BadInput{"bad integrator", "[integrator]\nmethod = \"euler\"\n", 2, 10,
                 "integrator.method: must be one of"},
        BadInput{"bad joint", "[[torque]]\njoint = 5\n", 2, 9,
                 "torque[0].joint: must be an active joint, 2 to 3"},
        BadInput{"initial q length", "[initial]\nq = [0.1]\n", 2, 5,
                 "initial.q: must have 2 entries (got 1)"},
        BadInput{"negative step time",
                 "[[torque]]\njoint = 2\nsteps = [{ value = 1, start = -2 }]\n", 3, 31,
                 "torque[0].steps[0].start: must be in [0, 100000] s (got -2)"},
        BadInput{"TOML syntax", "duration = = 1\n", 1, 12, ""}));

TEST(EmbeddedScenarios, AreTheAssetFilesAndAllParse) {
  ASSERT_GE(embeddedScenarios().size(), 8u);
  for (const auto& e : embeddedScenarios()) {
    const Scenario sc = embeddedScenario(e.name);
    EXPECT_EQ(sc.name, e.name);
    EXPECT_EQ(sc.source, "embedded:" + e.name);
  }
  EXPECT_THROW(embeddedScenario("nope"), std::out_of_range);
}

}  // namespace
}  // namespace spacearm::scenario

namespace spacearm::scenario {
namespace {

TEST(ScenarioLoaderSweep, ReadsTheSweepTableWithItsDefaults) {
  const Scenario none = parseScenario("controllers = [\"pid\"]\n", "a.toml");
  EXPECT_FALSE(none.sweep);
  const Scenario sc = parseScenario(
      "controllers = [\"pid\"]\n[sweep]\nruns = 7\nparameters = [\"length\", \"mass\"]\n",
      "a.toml");
  ASSERT_TRUE(sc.sweep);
  EXPECT_EQ(sc.sweep->runs, 7);
  EXPECT_EQ(sc.sweep->spread, 0.2);
  EXPECT_EQ(sc.sweep->seed, 1u);
  EXPECT_EQ(sc.sweep->distribution, "uniform");
  // Kept in the one order (mass, inertia, length), whatever the file's.
  EXPECT_EQ(sc.sweep->parameters, (std::vector<std::string>{"mass", "length"}));
  const Scenario big = parseScenario(
      "controllers = [\"pid\"]\n[sweep]\nseed = 9007199254740992\nspread = 0.95\n", "a.toml");
  EXPECT_EQ(big.sweep->seed, std::uint64_t{1} << 53);
}

TEST(ScenarioLoaderSweep, TheResolvedScenarioKeepsTheSweepTable) {
  const Scenario sc = parseScenario(
      "controllers = [\"pid\"]\n[sweep]\nruns = 3\nspread = 0.125\nseed = 77\nparameters = "
      "[\"inertia\"]\n",
      "a.toml");
  const Scenario back = parseScenario(resolvedScenarioToml(sc), "b.toml");
  ASSERT_TRUE(back.sweep);
  EXPECT_EQ(back.sweep->runs, 3);
  EXPECT_EQ(back.sweep->spread, 0.125);
  EXPECT_EQ(back.sweep->seed, 77u);
  EXPECT_EQ(back.sweep->parameters, std::vector<std::string>{"inertia"});
  // Without a [sweep] table, none is written.
  EXPECT_EQ(
      resolvedScenarioToml(parseScenario("controllers = [\"pid\"]\n", "a.toml")).find("[sweep]"),
      std::string::npos);
}

}  // namespace
}  // namespace spacearm::scenario
