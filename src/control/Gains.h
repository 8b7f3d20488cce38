// PID-like gains of one active joint: normalized gains, their ranges, and Eq. (38).
#pragma once

namespace spacearm::control {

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
struct FixedGainParameters {
  NormalizedGains normalized;  // default: the centre of the ranges, alpha = 2 (smpid)
  GainRanges ranges;

  JointGains gains() const { return toJointGains(ranges, normalized); }
};

}  // namespace spacearm::control
