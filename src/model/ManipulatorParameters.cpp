// Table 4 and the checks that keep a parameter set physical.
#include "model/ManipulatorParameters.h"

#include "model/JointNumbering.h"
#include "model/RigidInertia.h"

#include <cmath>
#include <sstream>

namespace spacearm::model {

double ManipulatorParameters::totalMass() const {
  double M = 0;
  for (const auto& b : bodies) M += b.mass;
  return M;
}

Eigen::Matrix3d isotropicInertia(double I) {
  return I * Eigen::Matrix3d::Identity();
}

ManipulatorParameters table4() {
  return planarChain(2);
}

ManipulatorParameters planarChain(int arm_links) {
  ManipulatorParameters p;
  BodyParameters base;
  base.mass = 4.0;
  base.inertia = isotropicInertia(0.4);
  base.R = Eigen::Vector3d(0.5, 0, 0);
  p.bodies.push_back(base);
  for (int k = 0; k < arm_links; ++k) {
    BodyParameters link;
    link.mass = 1.0;
    link.inertia = isotropicInertia(0.1);
    link.L = Eigen::Vector3d(0.5, 0, 0);
    link.R = Eigen::Vector3d(0.5, 0, 0);
    p.bodies.push_back(link);
    p.joint_axes.push_back(Eigen::Vector3d::UnitZ());
  }
  return p;
}

namespace {
std::string bodyName(std::size_t i) {
  return i == 0 ? std::string("base") : "link " + std::to_string(i + 1);
}
}  // namespace

bool movesInAPlane(const ManipulatorParameters& p) {
  for (const Eigen::Vector3d& axis : p.joint_axes)
    if (axis.x() != 0 || axis.y() != 0 || axis.z() == 0) return false;
  for (const BodyParameters& b : p.bodies)
    if (b.L.z() != 0 || b.R.z() != 0 || b.inertia(0, 2) != 0 || b.inertia(2, 0) != 0 ||
        b.inertia(1, 2) != 0 || b.inertia(2, 1) != 0)
      return false;
  return true;
}

bool sameSystem(const ManipulatorParameters& a, const ManipulatorParameters& b) {
  if (a.bodies.size() != b.bodies.size() || a.joint_axes != b.joint_axes) return false;
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const auto &x = a.bodies[i], &y = b.bodies[i];
    if (x.mass != y.mass || x.inertia != y.inertia || x.L != y.L || x.R != y.R) return false;
  }
  return true;
}

std::vector<std::string> validate(const ManipulatorParameters& p) {
  std::vector<std::string> problems;
  if (p.bodies.size() < 2) problems.push_back("the system needs a base and at least one arm link");
  if (p.joint_axes.size() + 1 != p.bodies.size())
    problems.push_back("one joint axis per arm link is needed");
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const auto& b = p.bodies[i];
    if (!(b.mass > 0) || !std::isfinite(b.mass))
      problems.push_back(bodyName(i) + ": mass must be positive");
    const std::string inertia = inertiaProblem(b.inertia);
    if (!inertia.empty()) problems.push_back(bodyName(i) + ": " + inertia);
    if (inertia == kInertiaNotSymmetric) continue;
    if (!b.L.allFinite() || !b.R.allFinite())
      problems.push_back(bodyName(i) + ": L and R must be finite");
  }
  for (std::size_t k = 0; k < p.joint_axes.size(); ++k) {
    const double n = p.joint_axes[k].norm();
    if (!std::isfinite(n) || std::abs(n - 1) > 1e-9)
      problems.push_back("joint " + model::jointLabel(k) + ": axis must be a unit vector");
  }
  return problems;
}

}  // namespace spacearm::model
