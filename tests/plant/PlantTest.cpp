// The initial state and the geometry of both plants: C0, momentum, and the DEM's kinematic match.
#include "plant/Plant.h"

#include <gtest/gtest.h>

#include <random>

#include "plant/TestSystems.h"

namespace spacearm::plant {
namespace {

using testing::NoTorque;
using testing::testSystem;

// The geometry of docs/readings.md at zero angles with C0 at the origin: C1 = -0.5, J2 = 0, ...,
// end effector = 2.0.
TEST(Plant, Table4StretchedPoseHasTheDocumentedPositions) {
  const Plant ff(PlantKind::FreeFloating, model::table4(), std::make_shared<NoTorque>());
  const SimTK::State s = ff.makeInitialState({});
  const PlantReadout r = ff.readout(s);
  EXPECT_NEAR(r.p_GE.x(), 2.0, 1e-15);
  EXPECT_NEAR(r.p_GE.tail<2>().norm(), 0.0, 1e-15);
  EXPECT_LT(r.p_GC0.norm(), 1e-15);
  const SimTK::Vec3 base =
      ff.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1)).getBodyOriginLocation(s);
  EXPECT_NEAR(base[0], -0.5, 1e-15);
}

// Any initial state: C0 at the origin, zero linear momentum; the angular momentum is what the
// given rates make it.
TEST(Plant, InitialStateCentresTheMassAndCancelsLinearMomentum) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int which = 0; which < 3; ++which) {
    const auto params = testSystem(which);
    const Plant ff(PlantKind::FreeFloating, params, std::make_shared<NoTorque>());
    const int n = ff.activeJointCount();
    InitialConditions ic;
    ic.q = Eigen::VectorXd::NullaryExpr(n, [&] { return 2 * u(rng); });
    ic.dq = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
    ic.base_attitude = Eigen::Quaterniond(1, u(rng), u(rng), u(rng)).normalized();
    ic.base_angular_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const SimTK::State s = ff.makeInitialState(ic);
    EXPECT_LT(ff.readout(s).p_GC0.norm(), 1e-14);
    const SimTK::Vec3 p = ff.matter().calcSystemMomentumAboutGroundOrigin(s)[1];
    EXPECT_LT(p.norm(), 1e-14);
    EXPECT_LT((ff.readout(s).q - ic.q).norm(), 1e-15);
  }
}

// setPose on a reused state (from a moving one, too) gives exactly the Q of a fresh initial
// state at rest: same attitude, angles and C0 at the origin.
TEST(Plant, SetPoseInPlaceMatchesAFreshInitialState) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (PlantKind kind : {PlantKind::FreeFloating, PlantKind::Dem}) {
    const Plant p(kind, testSystem(1), std::make_shared<NoTorque>());
    const int n = p.activeJointCount();
    InitialConditions moving;
    moving.q = Eigen::VectorXd::Constant(n, 0.3);
    moving.dq = Eigen::VectorXd::Constant(n, 0.7);
    moving.base_angular_velocity = Eigen::Vector3d(0.1, 0.2, 0.3);
    SimTK::State reused = p.makeInitialState(moving);
    for (int trial = 0; trial < 5; ++trial) {
      InitialConditions ic;
      ic.q = Eigen::VectorXd::NullaryExpr(n, [&] { return 3 * u(rng); });
      ic.base_attitude = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      const SimTK::State fresh = p.makeInitialState(ic);
      p.setPose(reused, ic.q, ic.base_attitude);
      for (int i = 0; i < fresh.getNQ(); ++i) EXPECT_EQ(reused.getQ()[i], fresh.getQ()[i]) << i;
      EXPECT_EQ(reused.getU().normRMS(), 0.0);
      EXPECT_EQ((p.readout(reused).p_GE - p.readout(fresh).p_GE).norm(), 0.0);
    }
  }
}

// After an interpolation the attitude quaternion is off unit length: scaled back, the pose is
// the same and the norm exactly one (to rounding), on both trees.
TEST(Plant, NormalizeBaseAttitudeRestoresTheUnitQuaternion) {
  for (PlantKind kind : {PlantKind::FreeFloating, PlantKind::Dem}) {
    const Plant p(kind, model::table4(), std::make_shared<NoTorque>());
    InitialConditions ic;
    ic.q = Eigen::Vector2d(0.4, -0.3);
    ic.base_attitude = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
    SimTK::State s = p.makeInitialState(ic);
    const Eigen::Vector3d ee = p.readout(s).p_GE;
    const SimTK::Vector q0 = s.getQ();
    s.updQ()[0] *= 1 + 1e-9;  // the first four q are the quaternion
    s.updQ()[2] *= 1 - 2e-9;
    p.normalizeBaseAttitude(s);
    p.system().realize(s, SimTK::Stage::Velocity);
    double n2 = 0;
    for (int i = 0; i < 4; ++i) n2 += s.getQ()[i] * s.getQ()[i];
    EXPECT_NEAR(n2, 1.0, 4e-16);
    for (int i = 4; i < s.getNQ(); ++i) EXPECT_EQ(s.getQ()[i], q0[i]);  // the rest untouched
    EXPECT_LT((p.readout(s).p_GE - ee).norm(), 1e-8);
  }
}

// The DEM's end effector coincides with the free-floating one (relative to C0) at every pose,
// and the pivot is C0: the construction of Eq. (11), checked on Simbody's own kinematics.
TEST(Plant, DemEndEffectorCoincidesWithFreeFloatingEndEffector) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int which = 0; which < 3; ++which) {
    const auto params = testSystem(which);
    const Plant ff(PlantKind::FreeFloating, params, std::make_shared<NoTorque>());
    const Plant dem(PlantKind::Dem, params, std::make_shared<NoTorque>());
    for (int trial = 0; trial < 20; ++trial) {
      InitialConditions ic;
      ic.q = Eigen::VectorXd::NullaryExpr(ff.activeJointCount(), [&] { return 3 * u(rng); });
      ic.base_attitude = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      const PlantReadout a = ff.readout(ff.makeInitialState(ic));
      const PlantReadout b = dem.readout(dem.makeInitialState(ic));
      EXPECT_LT((a.p_GE - b.p_GE).norm(), 1e-14) << "system " << which;
      EXPECT_LT(b.p_GC0.norm(), 1e-15);
      EXPECT_LT(a.base_attitude.angularDistance(b.base_attitude), 1e-14);
    }
  }
}

// Same rates, same kinetic energy and angular momentum: T' = T is the DEM's defining property.
TEST(Plant, DemHasTheSameKineticEnergyAndMomentum) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int which = 0; which < 3; ++which) {
    const auto params = testSystem(which);
    const Plant ff(PlantKind::FreeFloating, params, std::make_shared<NoTorque>());
    const Plant dem(PlantKind::Dem, params, std::make_shared<NoTorque>());
    for (int trial = 0; trial < 20; ++trial) {
      const int n = ff.activeJointCount();
      InitialConditions ic;
      ic.q = Eigen::VectorXd::NullaryExpr(n, [&] { return 3 * u(rng); });
      ic.dq = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
      ic.base_attitude = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      ic.base_angular_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
      const PlantReadout a = ff.readout(ff.makeInitialState(ic));
      const PlantReadout b = dem.readout(dem.makeInitialState(ic));
      EXPECT_NEAR(a.kinetic_energy, b.kinetic_energy, 1e-13 * (1 + a.kinetic_energy));
      EXPECT_LT((a.L - b.L).norm(), 1e-13 * (1 + a.L.norm()));
    }
  }
}

}  // namespace
}  // namespace spacearm::plant
