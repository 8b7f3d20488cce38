// Whether a tensor can be a rigid body's inertia about its centre of mass.
#pragma once

#include <Eigen/Core>
#include <string>

namespace spacearm::model {

// Why `I` cannot be a rigid body's inertia tensor (not finite and symmetric, not positive
// definite, or against the triangle inequality), or empty when it can.
std::string inertiaProblem(const Eigen::Matrix3d& I);

// The first of those problems: the tensor is not a finite symmetric matrix.
extern const char* const kInertiaNotSymmetric;

}  // namespace spacearm::model
