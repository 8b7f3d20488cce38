// The Eigen model of the DEM against Simbody's own multibody algorithms on the DEM plant.
#include <gtest/gtest.h>

#include <random>

#include "model/DemDynamics.h"
#include "model/ReducedDynamics.h"
#include "plant/Plant.h"
#include "plant/TestSystems.h"

namespace spacearm::plant {
namespace {

using testing::testSystem;

struct RandomPose {
  Eigen::Quaterniond attitude;
  Eigen::VectorXd q, dq;
  Eigen::Vector3d w;
};

RandomPose randomPose(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  RandomPose p;
  p.attitude = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  p.q = Eigen::VectorXd::NullaryExpr(n, [&] { return 3 * u(rng); });
  p.dq = Eigen::VectorXd::NullaryExpr(n, [&] { return 2 * u(rng); });
  p.w = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

SimTK::State stateAt(const Plant& plant, const RandomPose& p) {
  InitialConditions ic;
  ic.q = p.q;
  ic.dq = p.dq;
  ic.base_attitude = p.attitude;
  ic.base_angular_velocity = p.w;
  return plant.makeInitialState(ic);
}

Eigen::VectorXd speeds(const RandomPose& p) {
  Eigen::VectorXd u(3 + p.q.size());
  u << p.w, p.dq;
  return u;
}

class DemModelVersusSimbody : public ::testing::TestWithParam<int> {};

// M' (Eigen, from Jacobians) equals Simbody's mass matrix of the DEM, same speeds, 1e-12.
// C' u equals Simbody's inverse dynamics residual at zero acceleration and no applied force.
TEST_P(DemModelVersusSimbody, MassAndCoriolisMatrices) {
  const auto params = testSystem(GetParam());
  const model::DemParameters dem = model::mapToDem(params);
  const Plant plant(PlantKind::Dem, params, std::make_shared<testing::NoTorque>());
  std::mt19937 rng(100 + GetParam());
  model::DemKinematics k(dem);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomPose p = randomPose(rng, plant.activeJointCount());
    const SimTK::State s = stateAt(plant, p);
    SimTK::Matrix M_simbody;
    plant.matter().calcM(s, M_simbody);
    model::computeKinematics(dem, p.attitude.toRotationMatrix(), p.q, speeds(p), k);
    const Eigen::MatrixXd M = model::massMatrix(dem, k);
    ASSERT_EQ(M.rows(), M_simbody.nrow());
    for (int i = 0; i < M.rows(); ++i)
      for (int j = 0; j < M.cols(); ++j) EXPECT_NEAR(M(i, j), M_simbody(i, j), 1e-12);

    SimTK::Vector residual;
    plant.matter().calcResidualForceIgnoringConstraints(
        s, SimTK::Vector(), SimTK::Vector_<SimTK::SpatialVec>(), SimTK::Vector(), residual);
    const Eigen::VectorXd Cu = model::coriolisMatrix(dem, k) * speeds(p);
    for (int i = 0; i < Cu.size(); ++i) EXPECT_NEAR(Cu(i), residual[i], 1e-12);
  }
}

// A state with the given joint rates and the base rate that makes the angular momentum about
// C0 zero, found from Simbody's momentum alone (it is linear in the base rate).
SimTK::State zeroMomentumState(const Plant& plant, RandomPose p) {
  auto L = [&](const Eigen::Vector3d& w) {
    p.w = w;
    return plant.readout(stateAt(plant, p)).L;
  };
  const Eigen::Vector3d L0 = L(Eigen::Vector3d::Zero());
  Eigen::Matrix3d A;
  for (int c = 0; c < 3; ++c) A.col(c) = L(Eigen::Vector3d::Unit(c)) - L0;
  p.w = -A.lu().solve(L0);
  return stateAt(plant, p);
}

// M*: twice Simbody's kinetic energy at zero momentum is dq^T M* dq (polarization gives every
// entry). C*: Simbody's forward dynamics at zero momentum gives ddq = M*^-1 (tau - C* dq). Both at
// random base attitudes, on both plants: the reduced model needs the joint angles only.
TEST_P(DemModelVersusSimbody, ReducedDynamicsIsTheZeroMomentumDynamics) {
  const auto params = testSystem(GetParam());
  const model::DemParameters dem = model::mapToDem(params);
  std::mt19937 rng(200 + GetParam());
  const int n = params.armLinkCount();
  for (PlantKind kind : {PlantKind::Dem, PlantKind::FreeFloating}) {
    for (int trial = 0; trial < 10; ++trial) {
      RandomPose p = randomPose(rng, n);
      const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(
          n, [&] { return std::uniform_real_distribution<double>(-1, 1)(rng); });
      const Plant plant(kind, params, std::make_shared<testing::ConstantTorque>(tau));
      model::ReducedDynamics r(dem);
      model::computeReducedDynamics(dem, p.q, p.dq, r);

      auto twiceEnergy = [&](const Eigen::VectorXd& dq) {
        RandomPose v = p;
        v.dq = dq;
        return 2 * plant.readout(zeroMomentumState(plant, v)).kinetic_energy;
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i), ej = Eigen::VectorXd::Unit(n, j);
          const double Mij = i == j
                                 ? twiceEnergy(ei)
                                 : (twiceEnergy(ei + ej) - twiceEnergy(ei) - twiceEnergy(ej)) / 2;
          EXPECT_NEAR(r.M(i, j), Mij, 1e-12) << toString(kind) << " M*(" << i << "," << j << ")";
        }

      SimTK::State s = zeroMomentumState(plant, p);
      plant.system().realize(s, SimTK::Stage::Acceleration);
      const SimTK::Vector& udot = s.getUDot();
      const Eigen::VectorXd ddq = r.M.ldlt().solve(tau - r.C * p.dq);
      for (int k = 0; k < n; ++k)
        EXPECT_NEAR(ddq(k), udot[udot.size() - n + k], 1e-11) << toString(kind) << " ddq" << k + 2;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Systems, DemModelVersusSimbody, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace spacearm::plant
