// URDF <visual> primitives carried into the model's bodies: shape, size and origin, in the
// body's frame at its centre of mass, for the base, a fixed link merged into it and an arm link.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/UrdfArm.h"

namespace spacearm::scenario {
namespace {

// The base's mass sits at (0, 0, 0.5) of the root; a fixed "deck" 1 m above the root carries a
// cylinder turned by rpy (pi/2, 0, 0); the arm link's centre of mass is 0.3 m along x from its
// joint (at z = 1.5 of the root), with a sphere and a mesh beside it.
const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="visuals">
  <link name="bus">
    <inertial><origin xyz="0 0 0.5"/><mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="0.1 0.2 0.3" rpy="0 0 0"/><geometry><box size="1 2 3"/></geometry></visual>
  </link>
  <joint name="deck_mount" type="fixed"><parent link="bus"/><child link="deck"/>
    <origin xyz="0 0 1"/></joint>
  <link name="deck">
    <visual><origin xyz="0 0 0.05" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.2" length="0.1"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute"><parent link="deck"/><child link="arm"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="arm">
    <inertial><origin xyz="0.3 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0.6 0 0"/><geometry><sphere radius="0.05"/></geometry></visual>
    <visual><origin xyz="0.3 0 0"/><geometry><mesh filename="meshes/arm.stl" scale="2 2 2"/></geometry></visual>
  </link>
</robot>)";

void expectVector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], 1e-12) << "component " << k;
}

TEST(UrdfVisuals, PrimitivesArriveInTheBodyFrameWithTheirOrigins) {
  const model::ManipulatorParameters p = parseUrdfArm(kUrdf, "/robots/visuals.urdf");
  ASSERT_EQ(p.bodies.size(), 2u);
  // The base: its box (root frame (0.1, 0.2, 0.3), the centre of mass at (0, 0, 0.5)) and the
  // deck's cylinder (root frame (0, 0, 1.05)).
  const auto& base = p.bodies[0].visuals;
  ASSERT_EQ(base.size(), 2u);
  EXPECT_EQ(base[0].shape, model::Visual::Shape::Box);
  expectVector(base[0].size, {1, 2, 3});
  expectVector(base[0].pose.translation(), {0.1, 0.2, -0.2});
  EXPECT_TRUE(base[0].pose.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_EQ(base[1].shape, model::Visual::Shape::Cylinder);
  expectVector(base[1].size, {0.2, 0.2, 0.1});
  expectVector(base[1].pose.translation(), {0, 0, 0.55});
  // rpy (pi/2, 0, 0) turns the cylinder's z axis onto -y.
  expectVector(base[1].pose.linear() * Eigen::Vector3d::UnitZ(), {0, -1, 0});
  // The arm link: its centre of mass at (0.3, 0, 1.5) of the root.
  const auto& arm = p.bodies[1].visuals;
  ASSERT_EQ(arm.size(), 2u);
  EXPECT_EQ(arm[0].shape, model::Visual::Shape::Sphere);
  EXPECT_DOUBLE_EQ(arm[0].size.x(), 0.05);
  expectVector(arm[0].pose.translation(), {0.3, 0, 0});
  EXPECT_EQ(arm[1].shape, model::Visual::Shape::Mesh);
  EXPECT_EQ(arm[1].mesh_file, "/robots/meshes/arm.stl");
  expectVector(arm[1].size, {2, 2, 2});
  expectVector(arm[1].pose.translation(), {0, 0, 0});
}

TEST(UrdfVisuals, VisualsDoNotChangeTheDynamics) {
  const model::ManipulatorParameters p = parseUrdfArm(kUrdf, "visuals.urdf");
  EXPECT_DOUBLE_EQ(p.bodies[0].mass, 10);
  expectVector(p.bodies[0].R, {0, 0, 1.0});  // centre of mass (z 0.5) to the joint (z 1.5)
  expectVector(p.bodies[1].L, {0.3, 0, 0});
}

}  // namespace
}  // namespace spacearm::scenario
