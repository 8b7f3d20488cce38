// The equivalent box of a mass and an inertia tensor about its centre of mass.
#include "report/frames/BaseBox.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace spacearm::report {

EquivalentBox equivalentBox(double mass, const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig((inertia + inertia.transpose()) / 2);
  const Eigen::Vector3d I = eig.eigenvalues();
  EquivalentBox box;
  box.axes = eig.eigenvectors();
  if (box.axes.determinant() < 0) box.axes.col(2) *= -1;
  for (int k = 0; k < 3; ++k) {
    const double sq = 6 * (I[(k + 1) % 3] + I[(k + 2) % 3] - I[k]) / mass;
    box.half[k] = sq > 0 ? std::sqrt(sq) / 2 : 0;
  }
  const double floor = kMinEdgeShare * box.half.maxCoeff();
  box.half = box.half.cwiseMax(floor);
  return box;
}

}  // namespace spacearm::report
