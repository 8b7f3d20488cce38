// The time laws of the disturbances and their sums.
#include "sim/Disturbance.h"

#include <algorithm>
#include <cmath>

namespace spacearm::sim {

double DisturbanceTimeLaw::factor(double t, double epoch) const {
  if (!on(epoch)) return 0;
  if (kind == Kind::Step) return 1;
  return std::sin(angular_frequency * (t - start) + phase);
}

bool Disturbances::empty() const {
  return wrenches.empty() &&
         std::all_of(joints.begin(), joints.end(), [](const auto& j) { return j.empty(); });
}

double Disturbances::onset() const {
  double first = std::numeric_limits<double>::infinity();
  for (const auto& joint : joints)
    for (const auto& d : joint) first = std::min(first, d.law.start);
  for (const auto& w : wrenches) first = std::min(first, w.law.start);
  return first;
}

std::vector<double> Disturbances::switchTimes() const {
  std::vector<double> t;
  const auto add = [&t](const DisturbanceTimeLaw& law) {
    for (double v : {law.start, law.end})
      if (std::isfinite(v)) t.push_back(v);
  };
  for (const auto& joint : joints)
    for (const auto& d : joint) add(d.law);
  for (const auto& w : wrenches) add(w.law);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

Eigen::VectorXd Disturbances::jointTorques(int n, double t, double epoch) const {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n && k < static_cast<int>(joints.size()); ++k)
    for (const auto& j : joints[k]) d(k) += j.value * j.law.factor(t, epoch);
  return d;
}

void Disturbances::appendWrenches(double t, double epoch,
                                  std::vector<plant::ExternalWrench>& out) const {
  for (const auto& w : wrenches) {
    if (!w.law.on(epoch)) continue;
    const double f = w.law.factor(t, epoch);
    out.push_back({w.wrench.body, f * w.wrench.force, f * w.wrench.torque});
  }
}

}  // namespace spacearm::sim
