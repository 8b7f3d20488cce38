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
  r.u.setZero(3 + n);

  computeKinematics(dem, R_identity, q, r.u, r.kinematics);  // r.u = 0: the pose's M'
  massMatrix(dem, r.kinematics, r.Mp);
  const auto Mbb = r.Mp.topLeftCorner<3, 3>();
  const auto Mba = r.Mp.topRightCorner(3, n);
  const auto Maa = r.Mp.bottomRightCorner(n, n);
  const Eigen::LDLT<Eigen::Matrix3d> Mbb_ldlt(Mbb);
  r.G = Mbb_ldlt.solve(Mba);
  r.M = Maa;
  r.M.noalias() -= Mba.transpose() * r.G;

  // dM'/dq_k is dM'/dt along a unit rate of joint k with the base at rest (so its frame stays G).
  for (int k = 0; k < n; ++k) {
    r.u.setZero();
    r.u(3 + k) = 1;
    computeRates(dem, r.u, r.kinematics);
    massMatrixRate(dem, r.kinematics, r.dMp);
    const auto dMbb = r.dMp.topLeftCorner<3, 3>();
    const auto dMba = r.dMp.topRightCorner(3, n);
    const auto dMaa = r.dMp.bottomRightCorner(n, n);
    r.cross_term.noalias() = dMba.transpose() * r.G;
    Eigen::MatrixXd& dM = r.dM[k];
    dM = dMaa;
    dM -= r.cross_term;
    dM -= r.cross_term.transpose();
    r.cross_term.noalias() = dMbb * r.G;  // reused: 3 x n
    dM.noalias() += r.G.transpose() * r.cross_term;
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
