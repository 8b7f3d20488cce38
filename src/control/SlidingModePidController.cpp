// Eqs. (13-22): the sliding variable, the reference velocity, and the model-based torque.
#include "control/SlidingModePidController.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace spacearm::control {

SlidingModePidController::SlidingModePidController(std::string name,
                                                   const model::DemParameters& estimate,
                                                   std::vector<Reference> references,
                                                   const SlidingModeParameters& sliding_mode,
                                                   const GainSchedule& gains,
                                                   std::optional<LiteralReadingParameters> literal)
    : ModelBasedController(estimate, std::move(references)),
      name_(std::move(name)),
      sliding_mode_(sliding_mode),
      literal_(literal) {
  const int n = jointCount();
  const auto& sm = sliding_mode_;
  if (!fitsJoints(sm.joint_k1, n) || !fitsJoints(sm.joint_k2, n) || !fitsJoints(sm.joint_delta, n))
    throw std::invalid_argument(name_ +
                                ": per-joint k1, k2, delta need one entry per active joint");
  k1_.resize(n), k2_.resize(n), delta_.resize(n);
  for (int i = 0; i < n; ++i) {
    k1_(i) = ofJoint(sm.joint_k1, sm.k1, i);
    k2_(i) = ofJoint(sm.joint_k2, sm.k2, i);
    delta_(i) = ofJoint(sm.joint_delta, sm.delta, i);
    if (!(delta_(i) > 0))
      throw std::invalid_argument(name_ + ": the boundary layer delta must be positive");
  }
  if (const auto* fixed = std::get_if<FixedGainParameters>(&gains)) {
    if (!fitsJoints(fixed->joint_normalized, n) || !fitsJoints(fixed->joint_ranges, n) ||
        !fitsJoints(fixed->joint_scale, n))
      throw std::invalid_argument(name_ + ": per-joint gains need one entry per active joint");
    for (int i = 0; i < n; ++i) {
      fixed_gains_.push_back(fixed->gains(i));
      fixed_normalized_.push_back(fixed->normalizedOf(i));
      if (!(fixed_gains_[i].KD > 0) || !std::isfinite(fixed_gains_[i].KI))
        throw std::invalid_argument(name_ + ": fixed gains need K_D > 0 and a finite K_I");
    }
  } else {
    const auto& fuzzy = std::get<FuzzySchedulerParameters>(gains);
    if (!fitsJoints(fuzzy.joint_ranges, n))
      throw std::invalid_argument(name_ +
                                  ": per-joint gain ranges need one entry per active joint");
    for (int i = 0; i < n; ++i) schedulers_.emplace_back(fuzzy.ofJoint(i));
  }
}

void SlidingModePidController::evaluate(const ControlInput& in, ControlOutput& out) {
  beginEvaluation(in, out);
  const int n = jointCount();
  for (int i = 0; i < n; ++i) {
    if (!fixed_gains_.empty()) {
      out.KPN(i) = fixed_normalized_[i].KPN;
      out.KDN(i) = fixed_normalized_[i].KDN;
      out.alpha(i) = fixed_normalized_[i].alpha;
      out.KP(i) = fixed_gains_[i].KP;
      out.KD(i) = fixed_gains_[i].KD;
      out.KI(i) = fixed_gains_[i].KI;
    } else {
      const ScheduledGains g = schedulers_[i].evaluate(out.e(i), out.de(i));
      out.KPN(i) = g.KPN;
      out.KDN(i) = g.KDN;
      out.alpha(i) = g.alpha;
      out.KP(i) = g.KP;
      out.KD(i) = g.KD;
      out.KI(i) = g.KI;
      out.KP_e(i) = g.KP_e;
      out.KP_de(i) = g.KP_de;
      out.KD_e(i) = g.KD_e;
      out.KD_de(i) = g.KD_de;
    }
  }

  const auto z = in.z.head(n);
  out.S = out.KD.cwiseProduct(out.de) + out.KP.cwiseProduct(out.e) + z;  // Eq. 14
  out.dz.head(n) = out.KI.cwiseProduct(out.e);
  double robust_sign = 1.0;
  if (literal_) {
    const auto int_e = in.z.tail(n);
    out.dqr = literal_->lambda1 * out.dqd + literal_->lambda2 * out.e + literal_->lambda3 * int_e;
    out.ddqr =
        literal_->lambda1 * out.ddqd + literal_->lambda2 * out.de + literal_->lambda3 * out.e;
    out.dz.tail(n) = out.e;
    robust_sign = literal_->robust_sign;
  } else {
    out.dqr = out.dqd + (out.KP.cwiseProduct(out.e) + z).cwiseQuotient(out.KD);
    out.ddqr =
        out.ddqd + (out.KP.cwiseProduct(out.de) + out.KI.cwiseProduct(out.e)).cwiseQuotient(out.KD);
  }

  evaluateEstimate(in, out);
  out.tau.noalias() = out.Mstar * out.ddqr;
  out.tau.noalias() += Cstar() * out.dqr;
  for (int i = 0; i < n; ++i) {
    const double k1 = k1_(i), k2 = k2_(i), delta = delta_(i);
    const double s = out.S(i);
    const double f = sliding_mode_.robust_term == RobustTerm::Saturation
                         ? std::clamp(s / delta, -1.0, 1.0)
                         : static_cast<double>((s > 0) - (s < 0));
    out.tau(i) += k1 * s + robust_sign * k2 * f;
  }
}

}  // namespace spacearm::control
