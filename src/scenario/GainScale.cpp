// The inertia ratio of each joint to the paper's arm, applied to the torque-domain gains.
#include "scenario/GainScale.h"

#include <algorithm>

#include "model/DemParameters.h"
#include "model/ReducedDynamics.h"

namespace spacearm::scenario {

namespace {

// The diagonal of M* of `p` at `q` with zero rates.
Eigen::VectorXd reducedInertia(const model::ManipulatorParameters& p, const Eigen::VectorXd& q) {
  const model::DemParameters dem = model::mapToDem(p);
  const int n = dem.activeJointCount();
  model::ReducedDynamics r(dem);
  model::computeReducedDynamics(dem, q, Eigen::VectorXd::Zero(n), r);
  return r.M.diagonal();
}

std::vector<double> scaled(const std::vector<double>& joints, double all,
                           const std::vector<double>& factor) {
  std::vector<double> out(factor.size());
  for (std::size_t j = 0; j < factor.size(); ++j)
    out[j] = factor[j] * (joints.empty() ? all : joints[j]);
  return out;
}

}  // namespace

GainScale inertiaGainScale(const model::ManipulatorParameters& p, const Eigen::VectorXd& q) {
  const model::ManipulatorParameters paper = model::table4();
  const Eigen::VectorXd paper_inertia =
      reducedInertia(paper, Eigen::VectorXd::Zero(paper.armLinkCount()));
  GainScale s;
  s.paper_inertia = paper_inertia.maxCoeff();
  const Eigen::VectorXd m = reducedInertia(p, q);
  for (int j = 0; j < m.size(); ++j) {
    s.inertia.push_back(m(j));
    s.factor.push_back(m(j) / s.paper_inertia);
  }
  return s;
}

void applyGainScale(const GainScale& scale, control::ControllerSettings& c) {
  std::vector<double>& pid = c.pid.gains.joint_scale;
  pid = scaled(pid, 1.0, scale.factor);
  control::SlidingModeParameters& sm = c.sliding_mode;
  sm.joint_k1 = scaled(sm.joint_k1, sm.k1, scale.factor);
  sm.joint_k2 = scaled(sm.joint_k2, sm.k2, scale.factor);
}

}  // namespace spacearm::scenario
