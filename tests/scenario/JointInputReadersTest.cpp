// The rest-to-rest [[reference]] kinds as read: their fields, the defaults from the joint's
// start angle, and what the run's metrics take from them.
#include <gtest/gtest.h>

#include <variant>

#include "scenario/ScenarioLoader.h"

namespace spacearm::scenario {
namespace {

TEST(JointInputReaders, AQuinticAndATrapezoidStartWhereTheJointIsUnlessTold) {
  const Scenario sc = parseScenario(R"(
controllers = ["ctc"]
[initial]
q = [0.3, -0.1]
[[reference]]
joint = 2
kind = "quintic"
value = 1.2
start = 2
end = 7
[[reference]]
joint = 3
kind = "trapezoid"
value = 0.4
max_rate = 0.2
max_acceleration = 0.5
)",
                                    "smooth.toml");
  const auto& quintic = std::get<control::QuinticReference>(sc.references[0].shape());
  EXPECT_EQ(quintic.initial, 0.3);  // [initial] q of joint 2
  EXPECT_EQ(quintic.value, 1.2);
  EXPECT_EQ(quintic.start, 2.0);
  EXPECT_EQ(quintic.end, 7.0);
  const auto& trapezoid = std::get<control::TrapezoidReference>(sc.references[1].shape());
  EXPECT_EQ(trapezoid.initial, -0.1);
  EXPECT_EQ(trapezoid.start, 0.0);
  EXPECT_EQ(trapezoid.max_rate, 0.2);
  EXPECT_EQ(trapezoid.max_acceleration, 0.5);
  EXPECT_EQ(sc.reference_origins[0], ReferenceOrigin::StartFromInitial);
  // The trapezoid's motion: d = 0.5 > v^2 / a = 0.08, so 0.4 s ramps and 0.5 / 0.2 - 0.4 s cruise.
  const auto motions = sc.references[1].motions();
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_NEAR(motions[0].duration, 2 * 0.4 + 2.1, 1e-12);
}

TEST(JointInputReaders, ASplineStartsAtItsFirstPoint) {
  const Scenario sc = parseScenario(R"(
controllers = ["ctc"]
[[reference]]
joint = 2
kind = "spline"
points = [[1, 0.2], [3, 0.8], [4.5, 0.5]]
)",
                                    "spline.toml");
  const auto& spline = std::get<control::SplineReference>(sc.references[0].shape());
  ASSERT_EQ(spline.points.size(), 3u);
  EXPECT_EQ(spline.points[1].time, 3.0);
  EXPECT_EQ(spline.points[1].value, 0.8);
  EXPECT_EQ(sc.reference_origins[0], ReferenceOrigin::Given);
  EXPECT_EQ(sc.references[0].at(3.0).qd, 0.8);
}

}  // namespace
}  // namespace spacearm::scenario
