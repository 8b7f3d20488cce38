// Which metrics tune takes and which joints a per-joint one counts: the joints whose reference
// moves for the tracking metrics, those with the limit for the limit metrics, read off the file.
#include "tune/TuneCriteria.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "scenario/ScenarioLoader.h"

namespace spacearm::tune {
namespace {

// Three joints: joint 2 follows a quintic, joint 3 a step, joint 4 holds; joint 3 has a velocity
// limit and joint 4 an effort limit.
scenario::Scenario threeJoints() {
  std::string text = "controllers = [\"pid\"]\nduration = 2.0\n";
  text += "[[system.body]]\nmass = 4.0\ninertia = 0.4\nR = [0.5, 0, 0]\n";
  for (const char* limits : {"", "velocity = 2.0\n", "effort = 30.0\n"})
    text += std::string("[[system.body]]\nmass = 1.0\ninertia = 0.1\nL = [0.5, 0, 0]\n") +
            "R = [0.5, 0, 0]\n" + limits;
  text += "[[reference]]\njoint = 2\nkind = \"quintic\"\nvalue = 0.5\nstart = 0.0\nend = 1.0\n";
  text += "[[reference]]\njoint = 3\nkind = \"step\"\nvalue = 0.2\n";
  return scenario::parseScenario(text, "three.toml");
}

TEST(TuneCriteria, TakesTheTrackingAndLimitMetricsButNotTheTasks) {
  const auto& keys = tunableMetrics();
  for (const char* key :
       {"iae", "tracking_error_max", "tracking_error_rms", "saturated_share", "velocity_excess"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  for (const char* key : {"ee_error_final", "base_rotation_final", "dV_rising_share"})
    EXPECT_EQ(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  EXPECT_THROW(checkTunableMetric("ee_error_final", "--criterion"), std::invalid_argument);
}

TEST(TuneCriteria, ATrackingMetricCountsTheJointsWhoseReferenceMoves) {
  const scenario::Scenario sc = threeJoints();
  EXPECT_EQ(countedJoints(sc, "tracking_error_max", "--criterion"),
            (std::vector<bool>{true, false, false}));
  EXPECT_EQ(countedJoints(sc, "iae", "--criterion"), (std::vector<bool>{true, true, true}));
}

TEST(TuneCriteria, ALimitMetricCountsTheJointsWithThatLimit) {
  const scenario::Scenario sc = threeJoints();
  EXPECT_EQ(countedJoints(sc, "velocity_excess", "--limit"),
            (std::vector<bool>{false, true, false}));
  EXPECT_EQ(countedJoints(sc, "saturated_share", "--limit"),
            (std::vector<bool>{false, false, true}));
  try {
    countedJoints(sc, "lower_excess", "--limit");
    FAIL() << "no joint has a lower limit";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lower_excess needs a joint with that limit"),
              std::string::npos)
        << e.what();
  }
}

TEST(TuneCriteria, ATrackingMetricWithoutAMovingReferenceIsRefused) {
  scenario::Scenario sc = threeJoints();
  sc.references.erase(sc.references.begin());  // joint 2 holds: only the step is left
  EXPECT_THROW(countedJoints(sc, "tracking_error_rms", "--criterion"), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::tune
