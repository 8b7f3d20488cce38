// PID-like gains of one active joint: normalized gains, their ranges, and Eq. (38).
#pragma once

#include <vector>

namespace spacearm::control {

// Joint i's value of a setting given for every joint (`all`) or per active joint (`joints`, one
// entry per joint; empty: `all` for each).
template <class T>
const T& ofJoint(const std::vector<T>& joints, const T& all, int i) {
  return joints.empty() ? all : joints[i];
}

// Whether a per-joint list fits n joints (empty: one value for all).
template <class T>
bool fitsJoints(const std::vector<T>& joints, int n) {
  return joints.empty() || static_cast<int>(joints.size()) == n;
}

// The gains of the sliding variable S = K_D de + K_P e + z (dz = K_I e) of one joint.
struct JointGains {
  double KP = 0.0;
  double KD = 1.0;
  double KI = 0.0;
};

// K'_p, K'_d in [0, 1] (Eqs. 32-33) and alpha = T_i / T_d (Eq. 37).
struct NormalizedGains {
  double KPN = 0.5;
  double KDN = 0.5;
  double alpha = 2.0;
};

// The min and max gains. The paper leaves them out (a reading, docs/readings.md): K_P in [4, 12],
// K_D in [2, 6].
struct GainRanges {
  double KP_min = 4.0;
  double KP_max = 12.0;
  double KD_min = 2.0;
  double KD_max = 6.0;
};

// K_P = K_Pmin + (K_Pmax - K_Pmin) K'_p, K_D likewise, K_I = K_P^2 / (alpha K_D) (Eq. 38).
JointGains toJointGains(const GainRanges& ranges, const NormalizedGains& normalized);

// Fixed gains given in the paper's normalized terms (the smpid and pid baselines).
// `normalized` and `ranges` hold for every joint unless `joint_normalized` or `joint_ranges`
// give one entry per active joint. `joint_scale` multiplies joint i's K_P, K_D and K_I (so K_I
// stays K_P^2 / (alpha K_D)): how the torque-domain gains of one arm are carried to a heavier
// joint (docs/tuning.md, "Gains on another arm").
struct FixedGainParameters {
  NormalizedGains normalized;  // default: the centre of the ranges, alpha = 2 (smpid)
  GainRanges ranges;
  std::vector<NormalizedGains> joint_normalized;  // per active joint (empty: `normalized`)
  std::vector<GainRanges> joint_ranges;           // per active joint (empty: `ranges`)
  std::vector<double> joint_scale;                // per active joint (empty: 1 for each)

  const NormalizedGains& normalizedOf(int i) const {
    return ofJoint(joint_normalized, normalized, i);
  }
  const GainRanges& rangesOf(int i) const { return ofJoint(joint_ranges, ranges, i); }
  // Joint i's gains.
  double scaleOf(int i) const { return joint_scale.empty() ? 1.0 : joint_scale[i]; }
  JointGains gains(int i) const;
  // The gains every joint has when none is given per joint.
  JointGains gains() const { return toJointGains(ranges, normalized); }
};

}  // namespace spacearm::control
