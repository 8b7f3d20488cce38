// Evaluation of prescribed torque profiles.
#include "sim/TorqueProfile.h"

#include <algorithm>
#include <cmath>

namespace spacearm::sim {

double TorqueProfile::at(double t, double epoch) const {
  double tau = constant;
  for (const auto& s : steps)
    if (s.start <= epoch) tau += s.value;
  for (const auto& s : sinusoids) tau += s.amplitude * std::sin(s.angular_frequency * t + s.phase);
  return tau;
}

std::vector<double> OpenLoopDrive::breakpoints() const {
  std::vector<double> times;
  for (const auto& p : profiles_)
    for (const auto& s : p.steps) times.push_back(s.start);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

void OpenLoopDrive::evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                             Eigen::VectorXd& dz) const {
  tau.resize(in.q.size());
  for (int k = 0; k < tau.size(); ++k)
    tau(k) = k < static_cast<int>(profiles_.size()) ? profiles_[k].at(in.t, in.epoch) : 0.0;
  dz.resize(0);
}

}  // namespace spacearm::sim
