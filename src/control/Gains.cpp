// Eq. (38) and the de-normalization of Eqs. (32-33).
#include "control/Gains.h"

namespace spacearm::control {

JointGains toJointGains(const GainRanges& ranges, const NormalizedGains& normalized) {
  JointGains g;
  g.KP = ranges.KP_min + (ranges.KP_max - ranges.KP_min) * normalized.KPN;
  g.KD = ranges.KD_min + (ranges.KD_max - ranges.KD_min) * normalized.KDN;
  g.KI = g.KP * g.KP / (normalized.alpha * g.KD);
  return g;
}

JointGains FixedGainParameters::gains(int i) const {
  JointGains g = toJointGains(rangesOf(i), normalizedOf(i));
  if (joint_scale.empty()) return g;
  const double s = joint_scale[i];
  return {s * g.KP, s * g.KD, s * g.KI};
}

}  // namespace spacearm::control
