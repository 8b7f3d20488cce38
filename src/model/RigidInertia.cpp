// The checks that keep an inertia tensor physical.
#include "model/RigidInertia.h"

#include <Eigen/Eigenvalues>

namespace spacearm::model {

const char* const kInertiaNotSymmetric = "inertia must be a finite symmetric tensor";

std::string inertiaProblem(const Eigen::Matrix3d& I) {
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * (1 + I.norm()))
    return kInertiaNotSymmetric;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d d = eig.eigenvalues();  // ascending
  if (!(d(0) > 0)) return "inertia must be positive definite";
  if (d(0) + d(1) < d(2) * (1 - 1e-12))
    return "inertia violates the triangle inequality (no rigid body has it)";
  return "";
}

}  // namespace spacearm::model
