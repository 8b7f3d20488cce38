// M*(q) and C*(q, dq): the active-joint dynamics with the passive spherical joint eliminated.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/DemKinematics.h"

namespace spacearm::model {

// With zero angular momentum about C0 the passive joint's rate is fixed by the active rates, and
// the active joints obey M* ddq + C* dq = tau exactly (Routh reduction at zero momentum):
//   M* = M'_aa - M'_ab M'_bb^-1 M'_ba     (Schur complement; b = the 3 passive speeds)
//   C*_ij = sum_k Gamma_ijk dq_k,  Gamma_ijk = (dM*_ij/dq_k + dM*_ik/dq_j - dM*_jk/dq_i) / 2.
// Both depend on the joint angles only: M' is taken with the base rate in the base's own frame.
struct ReducedDynamics {
  explicit ReducedDynamics(const DemParameters& dem);

  Eigen::MatrixXd M;                // M*
  Eigen::MatrixXd C;                // C*
  std::vector<Eigen::MatrixXd> dM;  // dM*/dq_k, k = 0..n-1
  Eigen::MatrixXd G;                // M'_bb^-1 M'_ba: base rate = -G dq at zero momentum
  DemKinematics kinematics;         // workspace, as are the rest
  Eigen::MatrixXd Mp, dMp, cross_term;
  Eigen::VectorXd u;
};

// Fills r for joint angles q and rates dq (size n each).
void computeReducedDynamics(const DemParameters& dem, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& dq, ReducedDynamics& r);

}  // namespace spacearm::model
