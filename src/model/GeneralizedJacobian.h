// The generalized Jacobian matrix (GJM) of the free-floating arm (Umetani and Yoshida 1989).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/ManipulatorParameters.h"

namespace spacearm::model {

// The free-floating system at one pose, in the inertial frame G. The base speeds are
// x_b = [v_0; w_0] (the base's centre of mass C_1 and its angular velocity), so that
//   [v_E; w_E] = J_b x_b + J_m dq                                (end-effector velocity)
//   [P; L_1]   = H_b x_b + H_bm dq                               (momentum, L about C_1)
// with H_b and H_bm the base rows of the system's mass matrix in these speeds. At a total
// momentum h = [P; L_1], x_b = H_b^-1 (h - H_bm dq), and
//   [v_E; w_E] = J* dq + J_b H_b^-1 h,  J* = J_m - J_b H_b^-1 H_bm   (the GJM)
// The end effector is the last body's R past its centre of mass, as the plant's.
struct GeneralizedJacobian {
  explicit GeneralizedJacobian(const ManipulatorParameters& p);

  int n() const { return static_cast<int>(J_star.cols()); }

  // The pose, per body i (index 0 = the base), in G.
  std::vector<Eigen::Matrix3d> R_Gi;  // orientation
  std::vector<Eigen::Vector3d> p_Ci;  // centre of mass
  std::vector<Eigen::Vector3d> p_Ji;  // joint J_{i+1}, inboard of body i (index 0 unused)
  std::vector<Eigen::Vector3d> k_Ji;  // its unit axis (index 0 unused)
  Eigen::Vector3d p_E = Eigen::Vector3d::Zero();   // end effector
  Eigen::Vector3d p_GC = Eigen::Vector3d::Zero();  // system centre of mass C0

  Eigen::Matrix<double, 6, 6> J_b, H_b;
  Eigen::MatrixXd J_m, H_bm;     // 6 x n
  Eigen::MatrixXd H_b_inv_H_bm;  // 6 x n: x_b = -H_b_inv_H_bm dq at zero momentum
  Eigen::MatrixXd J_star;        // 6 x n, rows v_E (m/s), then w_E (rad/s)
};

// Fills g at the base pose (R_G0, base centre of mass p_G0) and joint angles q (size n).
void computeGeneralizedJacobian(const ManipulatorParameters& p, const Eigen::Matrix3d& R_G0,
                                const Eigen::Vector3d& p_G0,
                                const Eigen::Ref<const Eigen::VectorXd>& q, GeneralizedJacobian& g);

// The base speeds [v_0; w_0] at joint rates dq, for a total linear momentum P and angular
// momentum L_C about the system's centre of mass (both zero by default).
Eigen::Matrix<double, 6, 1> baseVelocity(const GeneralizedJacobian& g,
                                         const Eigen::Ref<const Eigen::VectorXd>& dq,
                                         const Eigen::Vector3d& P = Eigen::Vector3d::Zero(),
                                         const Eigen::Vector3d& L_C = Eigen::Vector3d::Zero());

// [v_E; w_E] at joint rates dq and that momentum: J* dq plus the momentum's drift.
Eigen::Matrix<double, 6, 1> endEffectorVelocity(
    const GeneralizedJacobian& g, const Eigen::Ref<const Eigen::VectorXd>& dq,
    const Eigen::Vector3d& P = Eigen::Vector3d::Zero(),
    const Eigen::Vector3d& L_C = Eigen::Vector3d::Zero());

// How far a Jacobian (J*, or its rows of v_E alone) is from a singularity: of J*, a dynamic
// singularity. J*'s rows mix m/s and rad/s, so its numbers depend on the units (m, rad).
struct JacobianConditioning {
  Eigen::VectorXd singular_values;  // min(6, n), largest first
  double condition_number = 0;      // largest / smallest; +inf when the smallest is 0
  // The product of the singular values: sqrt(det(J J^T)) when n >= rows, sqrt(det(J^T J)) when
  // n < rows (where det(J J^T) is 0 for every pose, e.g. a planar arm's 6 x 2 J*).
  double manipulability = 0;
};
JacobianConditioning conditioning(const Eigen::Ref<const Eigen::MatrixXd>& J);

}  // namespace spacearm::model
