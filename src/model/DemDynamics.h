// The DEM's equations of motion M'(q) du/dt + C'(q, u) u = tau' (Eq. 10), in Simbody's speeds.
#pragma once

#include <Eigen/Core>

#include "model/DemKinematics.h"

namespace spacearm::model {

// M' = sum_i m'_i Jv_i^T Jv_i + Jw_i^T I_Gi Jw_i, from kinematics computed at the pose.
Eigen::MatrixXd massMatrix(const DemParameters& dem, const DemKinematics& k);
void massMatrix(const DemParameters& dem, const DemKinematics& k, Eigen::MatrixXd& M);

// C' from Kane's form of the inertia forces (so that dM'/dt - 2C' is skew-symmetric):
// C' = sum_i m'_i Jv_i^T dJv_i + Jw_i^T (I_Gi dJw_i + [w_i]x I_Gi Jw_i), kinematics at (pose, u).
Eigen::MatrixXd coriolisMatrix(const DemParameters& dem, const DemKinematics& k);

// dM'/dt along the speeds u that the kinematics was computed with.
Eigen::MatrixXd massMatrixRate(const DemParameters& dem, const DemKinematics& k);
void massMatrixRate(const DemParameters& dem, const DemKinematics& k, Eigen::MatrixXd& dM);

}  // namespace spacearm::model
