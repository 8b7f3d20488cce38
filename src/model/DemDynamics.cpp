// Assembly of M', C' and dM'/dt from the body Jacobians.
#include "model/DemDynamics.h"

namespace spacearm::model {

namespace {
Eigen::Matrix3d inertiaInG(const DemParameters& dem, const DemKinematics& k, std::size_t i) {
  return k.R_Gi[i] * dem.links[i].inertia * k.R_Gi[i].transpose();
}
}  // namespace

void massMatrix(const DemParameters& dem, const DemKinematics& k, Eigen::MatrixXd& M) {
  M.setZero(k.nu(), k.nu());
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const Eigen::Matrix3d I = inertiaInG(dem, k, i);
    M.noalias() += dem.links[i].mass * k.Jv[i].transpose() * k.Jv[i];
    M.noalias() += k.Jw[i].transpose() * I * k.Jw[i];
  }
}

Eigen::MatrixXd massMatrix(const DemParameters& dem, const DemKinematics& k) {
  Eigen::MatrixXd M;
  massMatrix(dem, k, M);
  return M;
}

Eigen::MatrixXd coriolisMatrix(const DemParameters& dem, const DemKinematics& k) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k.nu(), k.nu());
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const Eigen::Matrix3d I = inertiaInG(dem, k, i);
    C.noalias() += dem.links[i].mass * k.Jv[i].transpose() * k.dJv[i];
    C.noalias() += k.Jw[i].transpose() * (I * k.dJw[i] + cross(k.w_Gi[i]) * I * k.Jw[i]);
  }
  return C;
}

void massMatrixRate(const DemParameters& dem, const DemKinematics& k, Eigen::MatrixXd& dM) {
  // a + a^T + b + b^T + Jw^T dI Jw, with a = m Jv^T dJv and b = Jw^T I dJw, accumulated in the
  // lower triangle and mirrored (dM is symmetric); no temporaries on the heap.
  dM.setZero(k.nu(), k.nu());
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const auto &Jv = k.Jv[i], &Jw = k.Jw[i], &dJv = k.dJv[i], &dJw = k.dJw[i];
    // A link at rest with Jacobians at rest adds exact zeros: every link before the moving joint
    // when M*'s derivatives take one joint's rate at a time (half the links on average).
    if (k.w_Gi[i].isZero(0) && dJv.isZero(0) && dJw.isZero(0)) continue;
    const Eigen::Matrix3d I = inertiaInG(dem, k, i);
    const Eigen::Matrix3d W = cross(k.w_Gi[i]);
    const Eigen::Matrix3d dI = W * I - I * W;
    const double m = dem.links[i].mass;
    for (int c = 0; c < k.nu(); ++c) {
      // Column c's factors once, so each entry is four dot products (the hot loop of M*'s
      // derivatives: n + 3 squared entries, n times per evaluation).
      const Eigen::Vector3d m_dJv = m * dJv.col(c), m_Jv = m * Jv.col(c);
      const Eigen::Vector3d e = I * dJw.col(c) + dI * Jw.col(c), I_Jw = I * Jw.col(c);
      for (int r = c; r < k.nu(); ++r)
        dM(r, c) +=
            Jv.col(r).dot(m_dJv) + dJv.col(r).dot(m_Jv) + Jw.col(r).dot(e) + dJw.col(r).dot(I_Jw);
    }
  }
  dM.triangularView<Eigen::StrictlyUpper>() = dM.transpose();
}

Eigen::MatrixXd massMatrixRate(const DemParameters& dem, const DemKinematics& k) {
  Eigen::MatrixXd dM;
  massMatrixRate(dem, k, dM);
  return dM;
}

}  // namespace spacearm::model
