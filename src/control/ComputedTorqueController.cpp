// Computed torque with the controller's reduced model M*, C*.
#include "control/ComputedTorqueController.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "control/Gains.h"

namespace spacearm::control {

ComputedTorqueController::ComputedTorqueController(const model::DemParameters& estimate,
                                                   std::vector<Reference> references,
                                                   const ComputedTorqueParameters& parameters)
    : ModelBasedController(estimate, std::move(references)),
      omega_(jointCount()),
      command_(Eigen::VectorXd::Zero(jointCount())) {
  const int n = jointCount();
  if (!fitsJoints(parameters.joint_omega, n))
    throw std::invalid_argument("ctc: per-joint omega needs one entry per active joint (" +
                                std::to_string(n) + ")");
  for (int i = 0; i < n; ++i) {
    omega_(i) = ofJoint(parameters.joint_omega, parameters.omega, i);
    if (!(omega_(i) > 0) || !std::isfinite(omega_(i)))
      throw std::invalid_argument("ctc: omega must be positive and finite");
  }
}

void computedTorqueCommand(const Eigen::VectorXd& omega,
                           const Eigen::Ref<const Eigen::VectorXd>& zi, const ControlOutput& out,
                           Eigen::VectorXd& command) {
  const Eigen::ArrayXd w = omega.array();
  const Eigen::ArrayXd w2 = w * w;
  command =
      (out.ddqd.array() + 3 * w * out.de.array() + 3 * w * w * out.e.array() + w2 * w * zi.array())
          .matrix();
}

void writeComputedTorqueDiagnostics(const Eigen::VectorXd& omega,
                                    const Eigen::Ref<const Eigen::VectorXd>& zi,
                                    ControlOutput& out) {
  const Eigen::ArrayXd w = omega.array();
  const Eigen::ArrayXd w2 = w * w;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.KPN.setConstant(nan);
  out.KDN.setConstant(nan);
  out.alpha.setConstant(nan);
  out.KD.setConstant(1.0);
  out.KP = (2 * w).matrix();
  out.KI = w2.matrix();
  out.S = (out.de.array() + 2 * w * out.e.array() + w2 * zi.array()).matrix();
  out.dqr = (out.dqd.array() + 2 * w * out.e.array() + w2 * zi.array()).matrix();
  out.ddqr = (out.ddqd.array() + 2 * w * out.de.array() + w2 * out.e.array()).matrix();
}

void ComputedTorqueController::evaluate(const ControlInput& in, ControlOutput& out) {
  beginEvaluation(in, out);
  const auto& zi = in.z;  // z' = int e
  computedTorqueCommand(omega_, zi, out, command_);
  evaluateEstimate(in, out);
  out.tau.noalias() = out.Mstar * command_;
  out.tau.noalias() += Cstar() * in.dq;
  out.dz = out.e;
  writeComputedTorqueDiagnostics(omega_, zi, out);
}

}  // namespace spacearm::control
