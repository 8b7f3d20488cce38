// Parameter validation: every impossible value is named.
#include "model/ManipulatorParameters.h"

#include <gtest/gtest.h>

namespace spacearm::model {
namespace {

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

TEST(ManipulatorParameters, Table4IsValid) {
  EXPECT_TRUE(validate(table4()).empty());
}

TEST(ManipulatorParameters, ImpossibleValuesAreNamed) {
  auto p = table4();
  p.bodies[1].mass = -1;
  EXPECT_TRUE(mentions(validate(p), "link 2: mass must be positive"));
  p = table4();
  p.bodies[0].inertia(0, 0) = -0.1;
  EXPECT_TRUE(mentions(validate(p), "base: inertia"));
  p = table4();
  p.bodies[2].inertia = Eigen::Vector3d(0.1, 0.1, 0.5).asDiagonal();  // 0.1 + 0.1 < 0.5
  EXPECT_TRUE(mentions(validate(p), "triangle inequality"));
  p = table4();
  p.joint_axes[1] = Eigen::Vector3d(0, 0, 2);
  EXPECT_TRUE(mentions(validate(p), "joint 3: axis must be a unit vector"));
}

}  // namespace
}  // namespace spacearm::model
