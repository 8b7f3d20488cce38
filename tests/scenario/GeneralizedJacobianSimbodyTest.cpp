// The GJM of model/ against Simbody's free-floating system, for the paper's arm and two URDF arms:
// the end effector's velocity at a zero-momentum state, and along a coasting run.
#include <gtest/gtest.h>

#include <Simbody.h>
#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <string>

#include "model/GeneralizedJacobian.h"
#include "plant/NoTorque.h"
#include "plant/Plant.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::scenario {
namespace {

const std::string kArms = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/";

struct Arm {
  std::string name;
  model::ManipulatorParameters params;
  Eigen::VectorXd q;  // the scenario's initial pose, the first pose tried
};

std::vector<Arm> arms() {
  const Scenario ur5 = loadScenarioFile(kArms + "ur5-step.toml");
  const Scenario ssrms = loadScenarioFile(kArms + "ssrms-step.toml");
  return {{"table4", model::table4(), Eigen::Vector2d(0.5, 1.0)},
          {"ur5", ur5.system, ur5.initial.q},
          {"ssrms", ssrms.system, ssrms.initial.q}};
}

Eigen::Vector3d toEigen(const SimTK::Vec3& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}
Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R[r][c];
  return m;
}

// The GJM at a Simbody state, from its base pose and joint angles alone.
void gjmAt(const plant::Plant& plant, const model::ManipulatorParameters& p, const SimTK::State& s,
           model::GeneralizedJacobian& g) {
  const SimTK::MobilizedBody& base = plant.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1));
  computeGeneralizedJacobian(p, toEigen(base.getBodyRotation(s)),
                             toEigen(base.getBodyOriginLocation(s)), plant.readout(s).q, g);
}

// A pose near the arm's own (the first is the scenario's), a random base attitude and joint
// rates, and the base's angular velocity from the GJM's zero-momentum condition; the plant sets
// the base's linear velocity for zero linear momentum itself.
plant::InitialConditions zeroMomentumState(const Arm& arm, int trial, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = arm.params.armLinkCount();
  plant::InitialConditions ic;
  ic.q = arm.q;
  ic.dq = Eigen::VectorXd(n);
  for (int k = 0; k < n; ++k) {
    if (trial > 0) ic.q(k) += 0.8 * u(rng);
    ic.dq(k) = 0.3 * u(rng);
  }
  const bool planar = arm.name == "table4";  // its base turns about z alone
  const Eigen::Vector3d axis =
      planar ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  ic.base_attitude = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI * u(rng), axis));
  model::GeneralizedJacobian g(arm.params);
  computeGeneralizedJacobian(arm.params, ic.base_attitude.toRotationMatrix(),
                             Eigen::Vector3d::Zero(), ic.q, g);
  ic.base_angular_velocity = model::baseVelocity(g, ic.dq).tail<3>();
  return ic;
}

// (a, c) At each state: Simbody's momentum is zero, and its end-effector velocity is J* dq.
TEST(GeneralizedJacobianSimbody, EndEffectorVelocityIsJStarDqAtZeroMomentum) {
  for (const Arm& arm : arms()) {
    SCOPED_TRACE(arm.name);
    const plant::Plant plant(plant::PlantKind::FreeFloating, arm.params,
                             std::make_shared<plant::NoTorque>());
    const int n = arm.params.armLinkCount();
    const SimTK::MobilizedBody& tip =
        plant.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(n + 1));
    const SimTK::Vec3 station(arm.params.bodies.back().R.x(), arm.params.bodies.back().R.y(),
                              arm.params.bodies.back().R.z());
    std::mt19937 rng(5);
    model::GeneralizedJacobian g(arm.params);
    for (int trial = 0; trial < 5; ++trial) {
      const SimTK::State s = plant.makeInitialState(zeroMomentumState(arm, trial, rng));
      gjmAt(plant, arm.params, s, g);
      const Eigen::VectorXd dq = plant.readout(s).dq;
      EXPECT_LT((g.p_E - plant.readout(s).p_GE).norm(), 1e-12 * g.p_E.norm() + 1e-12);
      // The momentum's scale: what the joints' motion alone would carry.
      const double scale = (g.H_bm * dq).norm();
      const SimTK::SpatialVec h = plant.matter().calcSystemCentralMomentum(s);
      EXPECT_LT(toEigen(h[0]).norm(), 1e-11 * scale);  // angular, about C0
      EXPECT_LT(toEigen(h[1]).norm(), 1e-11 * scale);  // linear
      Eigen::Matrix<double, 6, 1> simbody;
      simbody << toEigen(tip.findStationVelocityInGround(s, station)),
          toEigen(tip.getBodyAngularVelocity(s));
      const Eigen::Matrix<double, 6, 1> gjm = g.J_star * dq;
      EXPECT_LT((gjm - simbody).norm(), 1e-10 * simbody.norm()) << gjm.transpose() << "\n"
                                                                << simbody.transpose();
    }
  }
}

// (a) Along a coasting run (no torque, zero momentum, the base free), the end effector's position
// by central differences of Simbody's integrated states, and its body's angular velocity, against
// J* dq at the middle state, at several times.
TEST(GeneralizedJacobianSimbody, CentralDifferencesOfACoastingRunAgreeWithJStarDq) {
  for (const Arm& arm : arms()) {
    SCOPED_TRACE(arm.name);
    const plant::Plant plant(plant::PlantKind::FreeFloating, arm.params,
                             std::make_shared<plant::NoTorque>());
    const int n = arm.params.armLinkCount();
    const SimTK::MobilizedBody& tip =
        plant.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(n + 1));
    std::mt19937 rng(9);
    SimTK::RungeKuttaMersonIntegrator integ(plant.system());
    integ.setAccuracy(1e-12);
    SimTK::TimeStepper stepper(plant.system(), integ);
    stepper.initialize(plant.makeInitialState(zeroMomentumState(arm, 1, rng)));
    const double h = 1e-3;
    model::GeneralizedJacobian g(arm.params);
    for (const double t : {0.2, 0.5, 1.0}) {
      stepper.stepTo(t - h);
      const Eigen::Vector3d behind = plant.readout(integ.getState()).p_GE;
      const Eigen::Matrix3d R_behind = toEigen(tip.getBodyRotation(integ.getState()));
      stepper.stepTo(t);
      SimTK::State middle = integ.getState();  // a copy keeps what its cache holds only if realized
      plant.system().realize(middle, SimTK::Stage::Velocity);
      gjmAt(plant, arm.params, middle, g);
      const Eigen::Matrix<double, 6, 1> gjm = g.J_star * plant.readout(middle).dq;
      const Eigen::Vector3d w_tip = toEigen(tip.getBodyAngularVelocity(middle));
      stepper.stepTo(t + h);
      const Eigen::Vector3d v_fd = (plant.readout(integ.getState()).p_GE - behind) / (2 * h);
      // dR/dt = [w]x R: the angular velocity from the rotations' central difference.
      const Eigen::Matrix3d W = (toEigen(tip.getBodyRotation(integ.getState())) - R_behind) /
                                (2 * h) * g.R_Gi.back().transpose();
      const Eigen::Vector3d w_fd((W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2,
                                 (W(1, 0) - W(0, 1)) / 2);
      EXPECT_LT((gjm.head<3>() - v_fd).norm(), 1e-6 * v_fd.norm()) << "t = " << t;
      EXPECT_LT((gjm.tail<3>() - w_tip).norm(), 1e-9 * w_tip.norm()) << "t = " << t;
      EXPECT_LT((gjm.tail<3>() - w_fd).norm(), 1e-6 * w_tip.norm()) << "t = " << t;
    }
  }
}

}  // namespace
}  // namespace spacearm::scenario
