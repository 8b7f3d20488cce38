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

  // Workspace: scratch buffers that computeReducedDynamics overwrites on every call (their values
  // afterwards are intermediate results, not part of the answer). They live here, sized once by
  // the constructor, so that a caller that keeps one ReducedDynamics and refills it (every
  // controller does, at every evaluation) computes M*, C* without heap allocation. They are
  // public because this is a plain data struct filled by a free function, like M and C above
  // (parameters in DemParameters, results and scratch here); read only M, C, dM and G.
  DemKinematics kinematics;
  Eigen::MatrixXd Mp, dMp, cross_term;  // M', dM'/dq_k, a 3 x n or n x n product
  Eigen::VectorXd u;                    // the DEM speeds the kinematics are computed at
};

// Fills r for joint angles q and rates dq (size n each).
void computeReducedDynamics(const DemParameters& dem, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& dq, ReducedDynamics& r);

}  // namespace spacearm::model
