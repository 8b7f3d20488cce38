// Evaluation of prescribed torque profiles.
#include "sim/TorqueProfile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spacearm::sim {

double TorqueProfile::at(double t, double epoch) const {
  double tau = constant;
  for (const auto& s : steps)
    if (s.start <= epoch) tau += s.value;
  for (const auto& s : sinusoids) tau += s.amplitude * std::sin(s.angular_frequency * t + s.phase);
  return tau;
}

double OpenLoopDrive::nextBreakpoint(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (const auto& p : profiles_)
    for (const auto& s : p.steps)
      if (s.start > t) next = std::min(next, s.start);
  return next;
}

void OpenLoopDrive::evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                             Eigen::VectorXd& dz) const {
  tau.resize(in.q.size());
  for (int k = 0; k < tau.size(); ++k)
    tau(k) = k < static_cast<int>(profiles_.size()) ? profiles_[k].at(in.t, in.epoch) : 0.0;
  dz.resize(0);
}

}  // namespace spacearm::sim
