// M*, C* of the reduced active-joint dynamics: hand values at q = 0, finite differences, skewness.
#include "model/ReducedDynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "model/DemDynamics.h"

namespace spacearm::model {
namespace {

Eigen::MatrixXd reducedMass(const DemParameters& dem, const Eigen::VectorXd& q) {
  ReducedDynamics r(dem);
  computeReducedDynamics(dem, q, Eigen::VectorXd::Zero(q.size()), r);
  return r.M;
}

// Planar DEM of Table 4 stretched along x: pivot 0, C2' = 2/3, J3' = 13/12, C3' = 3/2. By hand,
// about the pivot and the joints (I + m r_a r_b for points on one line):
//   M'_11 = 0.4 + 1.8 (2/3)^2 + 0.1 + 1.2 (3/2)^2 + 0.1 = 4.1
//   M'_22 = 0.1 + 1.8 (1/3)^2 + 0.1 + 1.2 (7/6)^2 = 61/30,  M'_12 = 0.5 + 2.2 = 2.7
//   M'_33 = 0.1 + 1.2 (5/12)^2,  M'_13 = 0.1 + 1.2 (3/2)(5/12),  M'_23 = 0.1 + 1.2 (7/6)(5/12)
TEST(ReducedDynamics, HandValuesAtZeroPose) {
  const DemParameters dem = mapToDem(table4());
  DemKinematics k(dem);
  computeKinematics(dem, Eigen::Matrix3d::Identity(), Eigen::Vector2d::Zero(),
                    Eigen::VectorXd::Zero(5), k);
  const Eigen::MatrixXd Mp = massMatrix(dem, k);
  const double M11 = 4.1, M22 = 61.0 / 30, M12 = 2.7, M33 = 0.1 + 1.2 * 25 / 144,
               M13 = 0.1 + 1.2 * 1.5 * 5 / 12, M23 = 0.1 + 1.2 * 7 / 6 * 5 / 12;
  EXPECT_NEAR(Mp(2, 2), M11, 1e-14);
  EXPECT_NEAR(Mp(3, 3), M22, 1e-14);
  EXPECT_NEAR(Mp(2, 3), M12, 1e-14);
  EXPECT_NEAR(Mp(4, 4), M33, 1e-14);
  EXPECT_NEAR(Mp(2, 4), M13, 1e-14);
  EXPECT_NEAR(Mp(3, 4), M23, 1e-14);

  const Eigen::MatrixXd Ms = reducedMass(dem, Eigen::Vector2d::Zero());
  EXPECT_NEAR(Ms(0, 0), M22 - M12 * M12 / M11, 1e-14);  // 0.255, against M'_22 = 2.03
  EXPECT_NEAR(Ms(1, 1), M33 - M13 * M13 / M11, 1e-14);
  EXPECT_NEAR(Ms(0, 1), M23 - M12 * M13 / M11, 1e-14);
  EXPECT_NEAR(Ms(0, 0), 0.255, 5e-4);
  EXPECT_NEAR(Mp(3, 3) / Ms(0, 0), 8.0, 0.1);  // the "clamped base" mistake is ~8x
}

class ReducedDynamicsAtRandomPoses : public ::testing::TestWithParam<int> {};

ManipulatorParameters systemFor(int which) {
  if (which == 0) return table4();
  if (which == 1) return planarChain(3);
  ManipulatorParameters p = table4();  // non-parallel axes: joint 3 about a tilted axis
  p.joint_axes[1] = Eigen::Vector3d(0.3, 1.0, 0.4).normalized();
  p.bodies[1].inertia = Eigen::Vector3d(0.05, 0.12, 0.1).asDiagonal();
  return p;
}

// dM*/dq_k analytic against central differences; C* + C*^T = dM*/dt (i.e. dM*/dt - 2C* skew).
TEST_P(ReducedDynamicsAtRandomPoses, DerivativesAndSkewSymmetry) {
  const DemParameters dem = mapToDem(systemFor(GetParam()));
  const int n = dem.activeJointCount();
  std::mt19937 rng(42 + GetParam());
  std::uniform_real_distribution<double> angle(-3, 3), rate(-2, 2);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(n), dq(n);
    for (int i = 0; i < n; ++i) q(i) = angle(rng), dq(i) = rate(rng);
    ReducedDynamics r(dem);
    computeReducedDynamics(dem, q, dq, r);
    const double h = 1e-5;
    Eigen::MatrixXd dM_dt = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k);
      const Eigen::MatrixXd fd =
          (reducedMass(dem, q + h * e) - reducedMass(dem, q - h * e)) / (2 * h);
      EXPECT_LT((fd - r.dM[k]).norm(), 1e-8) << "dM*/dq" << k + 2;
      dM_dt += fd * dq(k);
    }
    EXPECT_LT((r.C + r.C.transpose() - dM_dt).norm(), 1e-8);
    const Eigen::MatrixXd N = dM_dt - 2 * r.C;
    EXPECT_LT((N + N.transpose()).norm(), 1e-8);
    // M* is symmetric positive definite.
    EXPECT_LT((r.M - r.M.transpose()).norm(), 1e-14);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(r.M).eigenvalues().minCoeff(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Systems, ReducedDynamicsAtRandomPoses, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace spacearm::model
