// Assembly of M', C' and dM'/dt from the body Jacobians.
#include "model/DemDynamics.h"

namespace spacearm::model {

namespace {
Eigen::Matrix3d inertiaInG(const DemParameters& dem, const DemKinematics& k, std::size_t i) {
  return k.R_Gi[i] * dem.links[i].inertia * k.R_Gi[i].transpose();
}
}  // namespace

Eigen::MatrixXd massMatrix(const DemParameters& dem, const DemKinematics& k) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(k.nu(), k.nu());
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    M.noalias() += dem.links[i].mass * k.Jv[i].transpose() * k.Jv[i];
    M.noalias() += k.Jw[i].transpose() * inertiaInG(dem, k, i) * k.Jw[i];
  }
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

Eigen::MatrixXd massMatrixRate(const DemParameters& dem, const DemKinematics& k) {
  Eigen::MatrixXd dM = Eigen::MatrixXd::Zero(k.nu(), k.nu());
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const Eigen::Matrix3d I = inertiaInG(dem, k, i);
    const Eigen::Matrix3d W = cross(k.w_Gi[i]);
    const Eigen::Matrix3d dI = W * I - I * W;
    const Eigen::MatrixXd a = dem.links[i].mass * k.Jv[i].transpose() * k.dJv[i];
    const Eigen::MatrixXd b = k.Jw[i].transpose() * I * k.dJw[i];
    dM += a + a.transpose() + b + b.transpose();
    dM.noalias() += k.Jw[i].transpose() * dI * k.Jw[i];
  }
  return dM;
}

}  // namespace spacearm::model
