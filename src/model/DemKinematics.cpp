// Forward kinematics of the DEM tree and the Jacobians the dynamics is assembled from.
#include "model/DemKinematics.h"

#include <Eigen/Geometry>

namespace spacearm::model {

DemKinematics::DemKinematics(const DemParameters& dem) {
  const std::size_t nb = dem.links.size();
  const int nu = 3 + dem.activeJointCount();
  R_Gi.assign(nb, Eigen::Matrix3d::Identity());
  for (auto* v : {&p_Ci, &p_Ji, &z_Ji, &w_Gi, &v_Ci, &v_Ji}) v->assign(nb, Eigen::Vector3d::Zero());
  for (auto* J : {&Jv, &Jw, &dJv, &dJw})
    J->assign(nb, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nu));
}

void computePose(const DemParameters& dem, const Eigen::Matrix3d& R_G1,
                 const Eigen::Ref<const Eigen::VectorXd>& q, DemKinematics& k) {
  const std::size_t nb = dem.links.size();

  // Positions, outward from the pivot.
  for (std::size_t i = 0; i < nb; ++i) {
    if (i == 0) {
      k.R_Gi[0] = R_G1;
      k.p_Ji[0].setZero();
    } else {
      const Eigen::Vector3d& axis = dem.joint_axes[i - 1];
      k.z_Ji[i] = k.R_Gi[i - 1] * axis;
      k.R_Gi[i] = k.R_Gi[i - 1] * Eigen::AngleAxisd(q(i - 1), axis).toRotationMatrix();
      k.p_Ji[i] = k.p_Ji[i - 1] + k.R_Gi[i - 1] * dem.links[i - 1].W;
    }
    k.p_Ci[i] = k.p_Ji[i] + k.R_Gi[i] * dem.links[i].lc;
  }
  k.p_E = k.p_Ji[nb - 1] + k.R_Gi[nb - 1] * dem.links[nb - 1].W;

  // Jacobians: the base's three rates turn everything about the pivot; joint j turns the links
  // outboard of it about z_Jj through p_Jj.
  for (std::size_t i = 0; i < nb; ++i) {
    auto &Jv = k.Jv[i], &Jw = k.Jw[i];
    Jv.setZero();
    Jw.setZero();
    Jw.leftCols<3>().setIdentity();
    Jv.leftCols<3>() = -cross(k.p_Ci[i]);
    for (std::size_t j = 1; j <= i; ++j) {
      const int c = 3 + static_cast<int>(j) - 1;
      const Eigen::Vector3d& z = k.z_Ji[j];
      Jw.col(c) = z;
      Jv.col(c) = z.cross(k.p_Ci[i] - k.p_Ji[j]);
    }
  }
}

void computeRates(const DemParameters& dem, const Eigen::Ref<const Eigen::VectorXd>& u,
                  DemKinematics& k) {
  const std::size_t nb = dem.links.size();

  // Velocities, outward from the pivot.
  for (std::size_t i = 0; i < nb; ++i) {
    if (i == 0) {
      k.v_Ji[0].setZero();
      k.w_Gi[0] = u.head<3>();
    } else {
      k.v_Ji[i] = k.v_Ji[i - 1] + k.w_Gi[i - 1].cross(k.R_Gi[i - 1] * dem.links[i - 1].W);
      k.w_Gi[i] = k.w_Gi[i - 1] + k.z_Ji[i] * u(3 + i - 1);
    }
    k.v_Ci[i] = k.v_Ji[i] + k.w_Gi[i].cross(k.R_Gi[i] * dem.links[i].lc);
  }

  // The Jacobians' time derivatives along u.
  for (std::size_t i = 0; i < nb; ++i) {
    auto &dJv = k.dJv[i], &dJw = k.dJw[i];
    dJv.setZero();
    dJw.setZero();
    dJv.leftCols<3>() = -cross(k.v_Ci[i]);
    for (std::size_t j = 1; j <= i; ++j) {
      const int c = 3 + static_cast<int>(j) - 1;
      const Eigen::Vector3d& z = k.z_Ji[j];
      const Eigen::Vector3d dz = k.w_Gi[j - 1].cross(z);  // z is fixed in link j-1
      const Eigen::Vector3d r = k.p_Ci[i] - k.p_Ji[j];
      const Eigen::Vector3d dr = k.v_Ci[i] - k.v_Ji[j];
      dJw.col(c) = dz;
      dJv.col(c) = dz.cross(r) + z.cross(dr);
    }
  }
}

void computeKinematics(const DemParameters& dem, const Eigen::Matrix3d& R_G1,
                       const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& u, DemKinematics& k) {
  computePose(dem, R_G1, q, k);
  computeRates(dem, u, k);
}

}  // namespace spacearm::model
