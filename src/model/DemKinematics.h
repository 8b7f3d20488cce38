// Positions, velocities and Jacobians of the DEM's bodies: the mutable data of one evaluation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/DemParameters.h"

namespace spacearm::model {

// Generalized speeds follow Simbody's Ball-then-Pin tree, so the two can be compared directly:
// u = [w_G1 (angular velocity of link 1' in the inertial frame G, expressed in G); dq_2..dq_{n+1}].
// With R_G1 = identity, the first three entries are equally the base rate in its own frame, the
// coordinates in which M' depends on the joint angles alone (what a controller uses).
struct DemKinematics {
  explicit DemKinematics(const DemParameters& dem);

  int nu() const { return static_cast<int>(Jv.front().cols()); }

  // Per link i' (index 0 = 1'), in G with the origin at the pivot C0.
  std::vector<Eigen::Matrix3d> R_Gi;              // orientation
  std::vector<Eigen::Vector3d> p_Ci;              // centre of mass
  std::vector<Eigen::Vector3d> p_Ji;              // joint J'_i (p_J0 = pivot = 0)
  std::vector<Eigen::Vector3d> z_Ji;              // axis of J'_i in G (index 0 unused)
  std::vector<Eigen::Vector3d> w_Gi;              // angular velocity
  std::vector<Eigen::Vector3d> v_Ci;              // velocity of the centre of mass
  std::vector<Eigen::Vector3d> v_Ji;              // velocity of the joint point
  Eigen::Vector3d p_E = Eigen::Vector3d::Zero();  // end effector
  // Jacobians (3 x nu): v_Ci = Jv[i] u, w_Gi = Jw[i] u, and their time derivatives along u.
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jv, Jw, dJv, dJw;
};

// Fills every field of k for the pose (R_G1, q) and speeds u (size 3 + n): computePose, then
// computeRates.
void computeKinematics(const DemParameters& dem, const Eigen::Matrix3d& R_G1,
                       const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& u, DemKinematics& k);
// The fields that depend on the pose alone: R_Gi, z_Ji, p_Ji, p_Ci, p_E, Jv, Jw.
void computePose(const DemParameters& dem, const Eigen::Matrix3d& R_G1,
                 const Eigen::Ref<const Eigen::VectorXd>& q, DemKinematics& k);
// The rest (w_Gi, v_Ji, v_Ci, dJv, dJw) for speeds u at the pose k already holds, so that
// several speeds at one pose (M*'s joint-angle derivatives) share its pose.
void computeRates(const DemParameters& dem, const Eigen::Ref<const Eigen::VectorXd>& u,
                  DemKinematics& k);

// [a]x, the cross-product matrix.
inline Eigen::Matrix3d cross(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace spacearm::model
