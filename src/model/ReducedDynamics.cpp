// The Schur complement of M', its joint-angle derivatives, and C* from Christoffel symbols.
#include "model/ReducedDynamics.h"

#include <Eigen/Cholesky>

#include "model/DemDynamics.h"

namespace spacearm::model {

ReducedDynamics::ReducedDynamics(const DemParameters& dem)
    : M(Eigen::MatrixXd::Zero(dem.activeJointCount(), dem.activeJointCount())),
      C(M),
      dM(dem.activeJointCount(), M),
      G(Eigen::MatrixXd::Zero(3, dem.activeJointCount())),
      kinematics(dem) {}

void computeReducedDynamics(const DemParameters& dem, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& dq, ReducedDynamics& r) {
  const int n = dem.activeJointCount();
  const Eigen::Matrix3d R_identity = Eigen::Matrix3d::Identity();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 + n);

  computeKinematics(dem, R_identity, q, u, r.kinematics);
  const Eigen::MatrixXd Mp = massMatrix(dem, r.kinematics);
  const auto Mbb = Mp.topLeftCorner<3, 3>();
  const auto Mba = Mp.topRightCorner(3, n);
  const auto Maa = Mp.bottomRightCorner(n, n);
  const Eigen::LDLT<Eigen::Matrix3d> Mbb_ldlt(Mbb);
  r.G = Mbb_ldlt.solve(Mba);
  r.M = Maa - Mba.transpose() * r.G;

  // dM'/dq_k is dM'/dt along a unit rate of joint k with the base at rest (so its frame stays G).
  for (int k = 0; k < n; ++k) {
    u.setZero();
    u(3 + k) = 1;
    computeKinematics(dem, R_identity, q, u, r.kinematics);
    const Eigen::MatrixXd dMp = massMatrixRate(dem, r.kinematics);
    const auto dMbb = dMp.topLeftCorner<3, 3>();
    const auto dMba = dMp.topRightCorner(3, n);
    const auto dMaa = dMp.bottomRightCorner(n, n);
    const Eigen::MatrixXd cross_term = dMba.transpose() * r.G;
    r.dM[k] = dMaa - cross_term - cross_term.transpose() + r.G.transpose() * dMbb * r.G;
  }

  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double c = 0;
      for (int k = 0; k < n; ++k)
        c += 0.5 * (r.dM[k](i, j) + r.dM[j](i, k) - r.dM[i](j, k)) * dq(k);
      r.C(i, j) = c;
    }
}

}  // namespace spacearm::model
