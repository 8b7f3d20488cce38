// The uniform box a rigid body's mass and principal moments of inertia describe: how the arm
// frames draw a base that has no visual of its own (docs/frames.md).
#pragma once

#include <Eigen/Core>

namespace spacearm::report {

struct EquivalentBox {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: the principal axes (det +1)
  Eigen::Vector3d half = Eigen::Vector3d::Zero();      // half edges along them, m
};

// A uniform box of mass m and edges a, b, c has I_1 = m (b^2 + c^2) / 12 (and cyclically), so
// a^2 = 6 (I_2 + I_3 - I_1) / m. An edge the moments make zero or negative (a flat body, or
// rounding) is kept at kMinEdgeShare of the longest, so that the box stays visible.
constexpr double kMinEdgeShare = 0.02;
EquivalentBox equivalentBox(double mass, const Eigen::Matrix3d& inertia);

}  // namespace spacearm::report
