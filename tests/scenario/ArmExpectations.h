// Expectations shared by the URDF tests: matrices entry by entry, and two arms body for body.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "model/ManipulatorParameters.h"

namespace spacearm::scenario {

inline void expectNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tolerance,
                       const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j)
      EXPECT_NEAR(a(i, j), b(i, j), tolerance) << what << " (" << i << ", " << j << ")";
}

// Masses, inertias, L, R and joint axes, body for body (names and limits aside).
inline void expectSameBodies(const model::ManipulatorParameters& a,
                             const model::ManipulatorParameters& b, double tolerance) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  ASSERT_EQ(a.joint_axes.size(), b.joint_axes.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const std::string body = "body " + std::to_string(i) + " " + a.bodies[i].name;
    EXPECT_NEAR(a.bodies[i].mass, b.bodies[i].mass, tolerance) << body;
    expectNear(a.bodies[i].inertia, b.bodies[i].inertia, tolerance, body + " inertia");
    if (i > 0) expectNear(a.bodies[i].L, b.bodies[i].L, tolerance, body + " L");
    expectNear(a.bodies[i].R, b.bodies[i].R, tolerance, body + " R");
    if (i > 0) expectNear(a.joint_axes[i - 1], b.joint_axes[i - 1], tolerance, body + " axis");
  }
}

}  // namespace spacearm::scenario
