// `[control] gain_scale = "inertia"`: the paper's torque-domain gains carried to another arm by
// the ratio of each joint's reduced inertia to the paper's arm's (docs/tuning.md).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "control/ControllerFactory.h"
#include "model/ManipulatorParameters.h"

namespace spacearm::scenario {

// What the scaling chose: per active joint, M*_jj of the arm at its initial pose and the factor
// s_j = M*_jj / J_paper, with J_paper = the largest diagonal entry of the paper's arm's M*
// (Table 4) at q = 0, the pose of the paper's cases.
struct GainScale {
  std::vector<double> inertia;  // M*_jj, kg m^2
  double paper_inertia = 0;     // J_paper, kg m^2
  std::vector<double> factor;   // s_j
};

// The scale of arm `p` at pose `q` (zero rates).
GainScale inertiaGainScale(const model::ManipulatorParameters& p, const Eigen::VectorXd& q);

// Multiplies what acts as a torque by s_j: pid's K_P, K_D, K_I (tau = K_D de + K_P e + z) and the
// sliding-mode k1, k2 (tau = M* ddq_r + C* dq_r + k1 S + k2 f(S)). The gain ranges of the
// sliding-mode laws and ctc's w act through M* and are kept.
void applyGainScale(const GainScale& scale, control::ControllerSettings& c);

}  // namespace spacearm::scenario
