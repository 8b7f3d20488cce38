// Computed torque with the controller's reduced model M*, C*.
#include "control/ComputedTorqueController.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace spacearm::control {

ComputedTorqueController::ComputedTorqueController(const model::DemParameters& estimate,
                                                   std::vector<Reference> references,
                                                   const ComputedTorqueParameters& parameters)
    : ModelBasedController(estimate, std::move(references)),
      parameters_(parameters),
      command_(Eigen::VectorXd::Zero(jointCount())) {
  if (!(parameters_.omega > 0) || !std::isfinite(parameters_.omega))
    throw std::invalid_argument("ctc: omega must be positive and finite");
}

void ComputedTorqueController::evaluate(const ControlInput& in, ControlOutput& out) {
  beginEvaluation(in, out);
  const double w = parameters_.omega;
  const auto& zi = in.z;  // z' = int e
  command_ = out.ddqd + 3 * w * out.de + 3 * w * w * out.e + w * w * w * zi;
  evaluateEstimate(in, out);
  out.tau.noalias() = out.Mstar * command_;
  out.tau.noalias() += Cstar() * in.dq;
  out.dz = out.e;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.KPN.setConstant(nan);
  out.KDN.setConstant(nan);
  out.alpha.setConstant(nan);
  out.KD.setConstant(1.0);
  out.KP.setConstant(2 * w);
  out.KI.setConstant(w * w);
  out.S = out.de + 2 * w * out.e + w * w * zi;
  out.dqr = out.dqd + 2 * w * out.e + w * w * zi;
  out.ddqr = out.ddqd + 2 * w * out.de + w * w * out.e;
}

}  // namespace spacearm::control
