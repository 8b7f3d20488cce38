// Prescribed joint torques (the `open-loop` drive): a constant, steps and sinusoids per joint.
#pragma once

#include <vector>

#include "plant/JointDrive.h"

namespace spacearm::sim {

struct TorqueStep {
  double value = 0;  // N m, added from `start` on
  double start = 0;  // s
};
struct TorqueSinusoid {
  double amplitude = 0;          // N m
  double angular_frequency = 1;  // rad/s
  double phase = 0;              // rad: amplitude * sin(angular_frequency * t + phase)
};
struct TorqueProfile {
  double constant = 0;  // N m
  std::vector<TorqueStep> steps;
  std::vector<TorqueSinusoid> sinusoids;

  // The torque at t; steps count as on when start <= epoch (see plant::DriveInput).
  double at(double t, double epoch) const;
};

// Drives every active joint with its own profile, open loop.
class OpenLoopDrive : public plant::JointDrive {
 public:
  explicit OpenLoopDrive(std::vector<TorqueProfile> per_joint) : profiles_(std::move(per_joint)) {}
  double nextBreakpoint(double t) const override;
  void evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                Eigen::VectorXd& dz) const override;

 private:
  std::vector<TorqueProfile> profiles_;
};

}  // namespace spacearm::sim
