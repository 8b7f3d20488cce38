// The systems the plant tests run on: Table 4, a 3-link planar arm, a 2-link arm with skew axes.
#pragma once

#include "model/ManipulatorParameters.h"
#include "plant/NoTorque.h"
#include "plant/Plant.h"

namespace spacearm::plant::testing {

inline model::ManipulatorParameters testSystem(int which) {
  if (which == 0) return model::table4();
  if (which == 1) return model::planarChain(3);
  model::ManipulatorParameters p = model::table4();
  p.joint_axes[1] = Eigen::Vector3d(0.3, 1.0, 0.4).normalized();
  p.bodies[1].inertia = Eigen::Vector3d(0.05, 0.12, 0.1).asDiagonal();
  p.bodies[2].L = Eigen::Vector3d(0.5, 0.1, 0);
  return p;
}

// Torque-free drive: the plant tests look at configurations, not at motion.
using plant::NoTorque;

// A fixed torque vector, to probe the forward dynamics.
class ConstantTorque : public JointDrive {
 public:
  explicit ConstantTorque(Eigen::VectorXd tau) : tau_(std::move(tau)) {}
  void evaluate(const DriveInput&, Eigen::VectorXd& tau, Eigen::VectorXd& dz) const override {
    tau = tau_;
    dz.resize(0);
  }

 private:
  Eigen::VectorXd tau_;
};

}  // namespace spacearm::plant::testing
