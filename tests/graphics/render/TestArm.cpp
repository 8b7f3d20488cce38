// The test arms, built with Simbody directly. Compiled as C++17 (Simbody 3.7 headers).
#include "TestArm.h"

namespace spacearm::graphics::render::test {

using namespace SimTK;

TestArm::TestArm() : matter(system) {
  matter.setShowDefaultGeometry(false);
  Body::Rigid baseBody(MassProperties(50, Vec3(0), UnitInertia(1, 1, 1)));
  baseBody.addDecoration(
      Transform(),
      DecorativeBrick(Vec3(kBaseHalf, kBaseHalf, 0.12)).setColor(Vec3(0.45, 0.55, 0.70)));
  base = MobilizedBody::Free(matter.Ground(), Transform(), baseBody, Transform());

  const Vec3 linkColour(0.90, 0.60, 0.00), jointColour(0.25, 0.25, 0.25);
  auto linkBody = [&](double L, bool tip) {
    Body::Rigid b(MassProperties(2, Vec3(L / 2, 0, 0), UnitInertia(0.01, L * L / 3, L * L / 3)));
    // DecorativeCylinder lies along y: turn it onto x.
    b.addDecoration(Transform(Rotation(-Pi / 2, ZAxis), Vec3(L / 2, 0, 0)),
                    DecorativeCylinder(0.05, L / 2).setColor(linkColour));
    b.addDecoration(Transform(), DecorativeSphere(0.08).setColor(jointColour));
    if (tip) b.addDecoration(Transform(Vec3(L, 0, 0)), DecorativeSphere(0.06).setColor(linkColour));
    return b;
  };
  link1 = MobilizedBody::Pin(base, Transform(Vec3(kBaseHalf, 0, 0)), linkBody(kLink1, false),
                             Transform());
  link2 =
      MobilizedBody::Pin(link1, Transform(Vec3(kLink1, 0, 0)), linkBody(kLink2, true), Transform());
  state = system.realizeTopology();
  pose(0, 0, 0, 0, 0);
}

void TestArm::pose(double x, double y, double theta, double q1, double q2) {
  base.setQToFitTransform(state, Transform(Rotation(theta, ZAxis), Vec3(x, y, 0)));
  link1.setOneQ(state, 0, q1);
  link2.setOneQ(state, 0, q2);
  system.realize(state, Stage::Position);
}

SingleLink::SingleLink(double length, double halfWidth, const Vec3& colour) : matter(system) {
  matter.setShowDefaultGeometry(false);
  Body::Rigid b(MassProperties(1, Vec3(length / 2, 0, 0),
                               UnitInertia(0.01, length * length / 3, length * length / 3)));
  b.addDecoration(Transform(Vec3(length / 2, 0, 0)),
                  DecorativeBrick(Vec3(length / 2, halfWidth, halfWidth)).setColor(colour));
  link = MobilizedBody::Pin(matter.Ground(), Transform(), b, Transform());
  state = system.realizeTopology();
  pose(0);
}

void SingleLink::pose(double q) {
  link.setOneQ(state, 0, q);
  system.realize(state, Stage::Position);
}

}  // namespace spacearm::graphics::render::test
