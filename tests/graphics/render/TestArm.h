// A small planar free-floating arm built in the test (no other layer): Free base with a brick,
// two Pin links along x with joint axes z, cylinders and joint spheres, an end-effector sphere.
#pragma once

#include <Simbody.h>

namespace spacearm::graphics::render::test {

struct TestArm {
  static constexpr double kLink1 = 1.0, kLink2 = 0.8, kBaseHalf = 0.3;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::MobilizedBody::Free base;
  SimTK::MobilizedBody::Pin link1, link2;
  SimTK::State state;

  TestArm();
  // Base at (x, y) turned by theta about z; joint angles q1, q2; realized to Position.
  void pose(double x, double y, double theta, double q1, double q2);
};

// One link of length L along its body's +x from a pin at the origin of Ground (axis z), drawn as
// a brick of the given colour: the simplest known pose.
struct SingleLink {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::MobilizedBody::Pin link;
  SimTK::State state;

  SingleLink(double length, double halfWidth, const SimTK::Vec3& colour);
  void pose(double q);
};

}  // namespace spacearm::graphics::render::test
