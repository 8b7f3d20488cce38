// The PID baseline and its diagnostics (the same S as the sliding-mode laws).
#include "control/PidController.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace spacearm::control {

PidController::PidController(const model::DemParameters& estimate,
                             std::vector<Reference> references, const PidParameters& parameters)
    : ModelBasedController(estimate, std::move(references)) {
  const int n = jointCount();
  const FixedGainParameters& g = parameters.gains;
  if (!fitsJoints(g.joint_normalized, n) || !fitsJoints(g.joint_ranges, n) ||
      !fitsJoints(g.joint_scale, n))
    throw std::invalid_argument("pid: per-joint gains need one entry per active joint (" +
                                std::to_string(n) + ")");
  for (Eigen::VectorXd* v : {&KPN_, &KDN_, &alpha_, &KP_, &KD_, &KI_}) v->resize(n);
  for (int i = 0; i < n; ++i) {
    const JointGains j = g.gains(i);
    if (!(j.KD > 0) || !std::isfinite(j.KI))
      throw std::invalid_argument("pid: gains need K_D > 0 and a finite K_I");
    KPN_(i) = g.normalizedOf(i).KPN, KDN_(i) = g.normalizedOf(i).KDN;
    alpha_(i) = g.normalizedOf(i).alpha;
    KP_(i) = j.KP, KD_(i) = j.KD, KI_(i) = j.KI;
  }
}

void PidController::evaluate(const ControlInput& in, ControlOutput& out) {
  beginEvaluation(in, out);
  out.KPN = KPN_;
  out.KDN = KDN_;
  out.alpha = alpha_;
  out.KP = KP_;
  out.KD = KD_;
  out.KI = KI_;

  out.tau = KD_.cwiseProduct(out.de) + KP_.cwiseProduct(out.e) + in.z;
  out.dz = KI_.cwiseProduct(out.e);
  out.S = out.tau;  // the PID torque is the sliding variable of Eq. (14)
  out.dqr = out.dqd + (KP_.cwiseProduct(out.e) + in.z).cwiseQuotient(KD_);
  out.ddqr = out.ddqd + (KP_.cwiseProduct(out.de) + KI_.cwiseProduct(out.e)).cwiseQuotient(KD_);
  evaluateEstimate(in, out);
}

}  // namespace spacearm::control
