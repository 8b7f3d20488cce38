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

// In the plane: every axis along +-z, every vector and principal axis in the xy-plane, exactly.
TEST(ManipulatorParameters, MovesInAPlaneOnlyWhenAxesVectorsAndInertiasAreInIt) {
  EXPECT_TRUE(movesInAPlane(table4()));
  EXPECT_TRUE(movesInAPlane(planarChain(5)));
  ManipulatorParameters down = table4();
  down.joint_axes[1] = -Eigen::Vector3d::UnitZ();  // turning the other way is still in the plane
  EXPECT_TRUE(movesInAPlane(down));
  ManipulatorParameters tilted = table4();
  tilted.joint_axes[0] = Eigen::Vector3d(0, 1e-9, 1).normalized();
  EXPECT_FALSE(movesInAPlane(tilted));
  ManipulatorParameters lifted = table4();
  lifted.bodies[2].R.z() = 0.01;  // the end effector above the plane
  EXPECT_FALSE(movesInAPlane(lifted));
  ManipulatorParameters offset = table4();
  offset.bodies[1].L.z() = -0.02;
  EXPECT_FALSE(movesInAPlane(offset));
  ManipulatorParameters skew = table4();
  skew.bodies[0].inertia(1, 2) = skew.bodies[0].inertia(2, 1) = 0.01;  // a principal axis off z
  EXPECT_FALSE(movesInAPlane(skew));
  ManipulatorParameters in_plane = table4();
  in_plane.bodies[1].inertia(0, 1) = in_plane.bodies[1].inertia(1, 0) = 0.01;  // about z: fine
  EXPECT_TRUE(movesInAPlane(in_plane));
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
