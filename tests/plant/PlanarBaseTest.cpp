// A planar base (Simbody's Planar, the DEM's pivot a Pin) against the spatial one (Free, Ball):
// the same forward dynamics for an arm in the plane, in the smaller state, and refused otherwise.
#include <gtest/gtest.h>

#include <random>

#include "plant/Plant.h"
#include "plant/TestSystems.h"

namespace spacearm::plant {
namespace {

using testing::ConstantTorque;
using testing::testSystem;

TEST(PlanarBase, HasThreeBaseCoordinatesInsteadOfSeven) {
  const auto drive = std::make_shared<ConstantTorque>(Eigen::Vector2d(0.1, 0.2));
  const Plant planar(PlantKind::FreeFloating, model::table4(), drive, BaseMotion::Planar);
  const Plant spatial(PlantKind::FreeFloating, model::table4(), drive);
  EXPECT_EQ(planar.baseMotion(), BaseMotion::Planar);
  EXPECT_EQ(spatial.baseMotion(), BaseMotion::Spatial);
  EXPECT_EQ(planar.system().getDefaultState().getNQ(), 3 + 2);  // x, y, yaw and the joints
  EXPECT_EQ(planar.system().getDefaultState().getNU(), 3 + 2);
  EXPECT_EQ(spatial.system().getDefaultState().getNQ(), 7 + 2);  // position, quaternion
  EXPECT_EQ(spatial.system().getDefaultState().getNU(), 6 + 2);
  const Plant dem(PlantKind::Dem, model::table4(), drive, BaseMotion::Planar);
  EXPECT_EQ(dem.system().getDefaultState().getNQ(), 1 + 2);  // the pivot's turn
}

// At the same planar state under the same torques, both bases give the same joint and base
// accelerations and the same readout: they are two coordinates of one motion.
TEST(PlanarBase, GivesTheSpatialBasesAccelerationsAtAPlanarState) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int which = 0; which < 2; ++which) {
    for (PlantKind kind : {PlantKind::FreeFloating, PlantKind::Dem}) {
      const model::ManipulatorParameters params = testSystem(which);
      const int n = params.armLinkCount();
      for (int trial = 0; trial < 4; ++trial) {
        const auto drive = std::make_shared<ConstantTorque>(
            Eigen::VectorXd::NullaryExpr(n, [&] { return 2 * u(rng); }));
        InitialConditions ic;
        ic.q = Eigen::VectorXd::NullaryExpr(n, [&] { return 2 * u(rng); });
        ic.dq = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
        ic.base_attitude =
            Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d::UnitZ()));
        ic.base_attitude.x() = ic.base_attitude.y() = 0;  // exactly, as a file would give it
        ic.base_angular_velocity = Eigen::Vector3d(0, 0, u(rng));
        const Plant planar(kind, params, drive, BaseMotion::Planar);
        const Plant spatial(kind, params, drive);
        const SimTK::State sp = planar.makeInitialState(ic);
        const SimTK::State ss = spatial.makeInitialState(ic);
        planar.system().realize(sp, SimTK::Stage::Acceleration);
        spatial.system().realize(ss, SimTK::Stage::Acceleration);
        const SimTK::UIndex j0p(sp.getNU() - n), j0s(ss.getNU() - n);
        for (int k = 0; k < n; ++k)
          EXPECT_NEAR(sp.getUDot()[j0p + k], ss.getUDot()[j0s + k], 1e-12) << which << " " << k;
        const auto& base_p = planar.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1));
        const auto& base_s = spatial.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1));
        EXPECT_LT(
            (base_p.getBodyAngularAcceleration(sp) - base_s.getBodyAngularAcceleration(ss)).norm(),
            1e-12);
        EXPECT_LT(
            (base_p.getBodyOriginAcceleration(sp) - base_s.getBodyOriginAcceleration(ss)).norm(),
            1e-12);
        const PlantReadout rp = planar.readout(sp), rs = spatial.readout(ss);
        EXPECT_LT((rp.p_GE - rs.p_GE).norm(), 1e-14);
        EXPECT_LT((rp.p_GC0 - rs.p_GC0).norm(), 1e-14);
        EXPECT_LT((rp.L - rs.L).norm(), 1e-13);
        EXPECT_NEAR(rp.kinetic_energy, rs.kinetic_energy, 1e-13);
        EXPECT_LT(rp.base_attitude.angularDistance(rs.base_attitude), 1e-14);
      }
    }
  }
}

TEST(PlanarBase, IsRefusedForAnArmOutOfThePlaneAndATiltedStart) {
  const auto drive = std::make_shared<ConstantTorque>(Eigen::Vector2d(0, 0));
  EXPECT_THROW(Plant(PlantKind::FreeFloating, testSystem(2), drive, BaseMotion::Planar),
               std::invalid_argument);
  const Plant planar(PlantKind::FreeFloating, model::table4(), drive, BaseMotion::Planar);
  InitialConditions tilted;
  tilted.base_attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  EXPECT_THROW(planar.makeInitialState(tilted), std::invalid_argument);
  InitialConditions rolling;
  rolling.base_angular_velocity = Eigen::Vector3d(0.01, 0, 0.2);
  EXPECT_THROW(planar.makeInitialState(rolling), std::invalid_argument);
  EXPECT_NO_THROW(planar.makeInitialState({}));
}

}  // namespace
}  // namespace spacearm::plant
