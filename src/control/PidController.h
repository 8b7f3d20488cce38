// The model-free PID baseline: tau = K_D de + K_P e + z, dz = K_I e, fixed gains (per joint).
#pragma once

#include <string>
#include <vector>

#include "control/Controller.h"
#include "control/Gains.h"

namespace spacearm::control {

// Default gains: K'_p = 0.75, K'_d = 0.5, alpha = 3 in the default ranges (K_P = 10, K_D = 4,
// K_I = 25/3). The estimate is used for the M* diagnostics only, never for the torque.
struct PidParameters {
  FixedGainParameters gains{NormalizedGains{0.75, 0.5, 3.0}, GainRanges{}, {}, {}, {}};
};

class PidController : public ModelBasedController {
 public:
  PidController(const model::DemParameters& estimate, std::vector<Reference> references,
                const PidParameters& parameters = {});

  std::string name() const override { return "pid"; }
  int integralStateSize() const override { return jointCount(); }
  void evaluate(const ControlInput& in, ControlOutput& out) override;

 private:
  // Per active joint: the normalized gains and K_P, K_D, K_I.
  Eigen::VectorXd KPN_, KDN_, alpha_, KP_, KD_, KI_;
};

}  // namespace spacearm::control
