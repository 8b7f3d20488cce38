// The equivalent box of a base and the arm-scaled sizes of the stick figure, against hand-computed
// values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "model/ManipulatorParameters.h"
#include "report/frames/ArmDrawing.h"
#include "report/frames/BaseBox.h"

using namespace spacearm;

namespace {

// The principal moments of a uniform box of mass m and edges a, b, c (any textbook).
Eigen::Vector3d boxMoments(double m, double a, double b, double c) {
  return Eigen::Vector3d(m * (b * b + c * c), m * (a * a + c * c), m * (a * a + b * b)) / 12;
}

TEST(BaseBox, ABoxOfKnownEdgesRoundTrips) {
  // 6 t, 3 x 3.5 x 4 m, turned 30 deg about (1, 2, 3): I = R diag(...) R^T.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.5235987755982988, Eigen::Vector3d(1, 2, 3).normalized())
          .toRotationMatrix();
  const Eigen::Matrix3d I = R * boxMoments(6000, 3, 3.5, 4).asDiagonal() * R.transpose();
  const report::EquivalentBox box = report::equivalentBox(6000, I);
  // Edges in the order of the moments (ascending), so the longest edge has the least moment.
  std::vector<double> edges{2 * box.half[0], 2 * box.half[1], 2 * box.half[2]};
  std::sort(edges.begin(), edges.end());
  EXPECT_NEAR(edges[0], 3.0, 1e-9);
  EXPECT_NEAR(edges[1], 3.5, 1e-9);
  EXPECT_NEAR(edges[2], 4.0, 1e-9);
  EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-12);
  // Each box axis is the turned axis of its edge: the 4 m edge lay along z.
  for (int k = 0; k < 3; ++k) {
    if (std::abs(2 * box.half[k] - 4.0) < 1e-9) {
      EXPECT_NEAR(std::abs(box.axes.col(k).dot(R.col(2))), 1.0, 1e-9);
    }
    if (std::abs(2 * box.half[k] - 3.0) < 1e-9) {
      EXPECT_NEAR(std::abs(box.axes.col(k).dot(R.col(0))), 1.0, 1e-9);
    }
  }
}

TEST(BaseBox, TableFourBaseIsACubeOfSideRootSixIOverM) {
  // m = 4 kg, I = 0.4 kg m^2 about every axis: a^2 = 6 (I + I - I) / m = 0.6 m^2.
  const report::EquivalentBox box = report::equivalentBox(4, model::isotropicInertia(0.4));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(2 * box.half[k], std::sqrt(0.6), 1e-12);
}

TEST(BaseBox, AFlatBodyKeepsAThinEdge) {
  // A plate of 2 x 1 m and no thickness: I = m/12 (1, 4, 5); the third edge is zero.
  const Eigen::Vector3d I = boxMoments(12, 2, 1, 0);
  const report::EquivalentBox box = report::equivalentBox(12, I.asDiagonal());
  std::vector<double> h{box.half[0], box.half[1], box.half[2]};
  std::sort(h.begin(), h.end());
  EXPECT_NEAR(h[2], 1.0, 1e-9);
  EXPECT_NEAR(h[1], 0.5, 1e-9);
  EXPECT_NEAR(h[0], report::kMinEdgeShare * 1.0, 1e-9);
}

TEST(ArmSizes, LinksScaleWithTheArmAboveAFloor) {
  // Table 4: 0.5 m from the base's centre of mass to J2, two links of 1 m: 2.5 m, so the rods
  // are 0.05 m thick (the figure is 2.5 + sqrt(0.6) m: the floor, 0.026 m, is below).
  const report::ArmSizes z = report::armSizes(model::table4());
  EXPECT_NEAR(z.armLength, 2.5, 1e-12);
  EXPECT_NEAR(z.link, 0.05, 1e-12);
  EXPECT_NEAR(z.joint, 0.08, 1e-12);
  // The same arm scaled by 8 (lengths x8, masses x512, inertias x8^5): every size x8.
  model::ManipulatorParameters big = model::table4();
  for (auto& b : big.bodies) {
    b.L *= 8;
    b.R *= 8;
    b.mass *= 512;
    b.inertia *= 32768;
  }
  EXPECT_NEAR(report::armSizes(big).link, 0.4, 1e-12);
  // A 0.1 m arm on Table 4's base: 0.02 x 0.1 = 2 mm would vanish beside the 0.77 m base; the
  // floor is 0.008 of (0.1 + sqrt(0.6)) m.
  model::ManipulatorParameters small = model::table4();
  small.bodies[0].R = Eigen::Vector3d(0.02, 0, 0);
  for (std::size_t i = 1; i < small.bodies.size(); ++i) {
    small.bodies[i].L = Eigen::Vector3d(0.02, 0, 0);
    small.bodies[i].R = Eigen::Vector3d(0.02, 0, 0);
  }
  EXPECT_NEAR(report::armSizes(small).link, 0.008 * (0.1 + std::sqrt(0.6)), 1e-12);
}

}  // namespace
