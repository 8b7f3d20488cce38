// The PID baseline and its diagnostics (the same S as the sliding-mode laws).
#include "control/PidController.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace spacearm::control {

PidController::PidController(const model::DemParameters& estimate,
                             std::vector<Reference> references, const PidParameters& parameters)
    : ModelBasedController(estimate, std::move(references)),
      parameters_(parameters),
      gains_(parameters.gains.gains()) {
  if (!(gains_.KD > 0) || !std::isfinite(gains_.KI))
    throw std::invalid_argument("pid: gains need K_D > 0 and a finite K_I");
}

void PidController::evaluate(const ControlInput& in, ControlOutput& out) {
  beginEvaluation(in, out);
  const auto& normalized = parameters_.gains.normalized;
  out.KPN.setConstant(normalized.KPN);
  out.KDN.setConstant(normalized.KDN);
  out.alpha.setConstant(normalized.alpha);
  out.KP.setConstant(gains_.KP);
  out.KD.setConstant(gains_.KD);
  out.KI.setConstant(gains_.KI);

  out.tau = gains_.KD * out.de + gains_.KP * out.e + in.z;
  out.dz = gains_.KI * out.e;
  out.S = out.tau;  // the PID torque is the sliding variable of Eq. (14)
  out.dqr = out.dqd + (gains_.KP * out.e + in.z) / gains_.KD;
  out.ddqr = out.ddqd + (gains_.KP * out.de + gains_.KI * out.e) / gains_.KD;
  evaluateEstimate(in, out);
}

}  // namespace spacearm::control
