// The DEM's kinematics: velocities against their Jacobians, the Jacobians' rates against finite
// differences along the motion, and the pose shared by several speeds.
#include "model/DemKinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace spacearm::model {
namespace {

// Table 4's arm with joint 3 about a tilted axis, so that nothing stays in a plane.
DemParameters spatialDem() {
  ManipulatorParameters p = table4();
  p.joint_axes[1] = Eigen::Vector3d(0.3, 1.0, 0.4).normalized();
  return mapToDem(p);
}

struct Sample {
  Eigen::Matrix3d R;
  Eigen::VectorXd q, u;
};

Sample randomSample(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  Sample s;
  s.R = Eigen::AngleAxisd(U(rng), Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized())
            .toRotationMatrix();
  s.q = Eigen::VectorXd::NullaryExpr(n, [&] { return U(rng); });
  s.u = Eigen::VectorXd::NullaryExpr(3 + n, [&] { return U(rng); });
  return s;
}

TEST(DemKinematics, VelocitiesAreTheirJacobiansTimesTheSpeeds) {
  const DemParameters dem = spatialDem();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Sample s = randomSample(rng, dem.activeJointCount());
    DemKinematics k(dem);
    computeKinematics(dem, s.R, s.q, s.u, k);
    for (std::size_t i = 0; i < dem.links.size(); ++i) {
      EXPECT_LT((k.Jv[i] * s.u - k.v_Ci[i]).norm(), 1e-13) << i;
      EXPECT_LT((k.Jw[i] * s.u - k.w_Gi[i]).norm(), 1e-13) << i;
    }
  }
}

// dJ/dt along u: the Jacobians at the pose moved by u for +-h (the base turned by w h, the joints
// by dq h), central differences.
TEST(DemKinematics, JacobianRatesAreTheirTimeDerivatives) {
  const DemParameters dem = spatialDem();
  const int n = dem.activeJointCount();
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Sample s = randomSample(rng, n);
    DemKinematics k(dem), plus(dem), minus(dem);
    computeKinematics(dem, s.R, s.q, s.u, k);
    const Eigen::Vector3d w = s.u.head<3>();
    for (auto [kin, sign] : {std::pair{&plus, 1.0}, std::pair{&minus, -1.0}}) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(sign * h * w.norm(), w.normalized()) * s.R;
      computeKinematics(dem, R, s.q + sign * h * s.u.tail(n), s.u, *kin);
    }
    for (std::size_t i = 0; i < dem.links.size(); ++i) {
      EXPECT_LT(((plus.Jv[i] - minus.Jv[i]) / (2 * h) - k.dJv[i]).norm(), 1e-7) << i;
      EXPECT_LT(((plus.Jw[i] - minus.Jw[i]) / (2 * h) - k.dJw[i]).norm(), 1e-7) << i;
    }
  }
}

// Rates at a held pose (computePose once, computeRates for each speed) are those computed whole.
TEST(DemKinematics, RatesAtAHeldPoseAreThoseOfTheWholeComputation) {
  const DemParameters dem = spatialDem();
  std::mt19937 rng(3);
  const Sample s = randomSample(rng, dem.activeJointCount());
  DemKinematics held(dem);
  computePose(dem, s.R, s.q, held);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd u = randomSample(rng, dem.activeJointCount()).u;
    computeRates(dem, u, held);
    DemKinematics whole(dem);
    computeKinematics(dem, s.R, s.q, u, whole);
    for (std::size_t i = 0; i < dem.links.size(); ++i) {
      EXPECT_EQ(held.R_Gi[i], whole.R_Gi[i]);
      EXPECT_EQ(held.p_Ci[i], whole.p_Ci[i]);
      EXPECT_EQ(held.Jv[i], whole.Jv[i]);
      EXPECT_EQ(held.Jw[i], whole.Jw[i]);
      EXPECT_EQ(held.v_Ci[i], whole.v_Ci[i]);
      EXPECT_EQ(held.w_Gi[i], whole.w_Gi[i]);
      EXPECT_EQ(held.dJv[i], whole.dJv[i]);
      EXPECT_EQ(held.dJw[i], whole.dJw[i]);
    }
    EXPECT_EQ(held.p_E, whole.p_E);
  }
}

}  // namespace
}  // namespace spacearm::model
