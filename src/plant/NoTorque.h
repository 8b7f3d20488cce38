// A drive that applies no torque: for plants that are only posed (frames, pictures, framing
// checks) or that move freely from their initial state.
#pragma once

#include "plant/JointDrive.h"

namespace spacearm::plant {

class NoTorque : public JointDrive {
 public:
  void evaluate(const DriveInput& in, Eigen::VectorXd& tau, Eigen::VectorXd& dz) const override {
    tau = Eigen::VectorXd::Zero(in.q.size());
    dz.resize(0);
  }
};

}  // namespace spacearm::plant
