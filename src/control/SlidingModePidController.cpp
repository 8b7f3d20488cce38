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
  if (!(sliding_mode_.delta > 0))
    throw std::invalid_argument(name_ + ": the boundary layer delta must be positive");
  if (const auto* fixed = std::get_if<FixedGainParameters>(&gains)) {
    fixed_gains_ = fixed->gains();
    fixed_normalized_ = fixed->normalized;
    if (!(fixed_gains_->KD > 0) || !std::isfinite(fixed_gains_->KI))
      throw std::invalid_argument(name_ + ": fixed gains need K_D > 0 and a finite K_I");
  } else {
    schedulers_.assign(jointCount(), FuzzyGainScheduler(std::get<FuzzySchedulerParameters>(gains)));
  }
}

void SlidingModePidController::evaluate(const ControlInput& in, ControlOutput& out) {
  beginEvaluation(in, out);
  const int n = jointCount();
  for (int i = 0; i < n; ++i) {
    if (fixed_gains_) {
      out.KPN(i) = fixed_normalized_->KPN;
      out.KDN(i) = fixed_normalized_->KDN;
      out.alpha(i) = fixed_normalized_->alpha;
      out.KP(i) = fixed_gains_->KP;
      out.KD(i) = fixed_gains_->KD;
      out.KI(i) = fixed_gains_->KI;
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
  const double k1 = sliding_mode_.k1, k2 = sliding_mode_.k2, delta = sliding_mode_.delta;
  for (int i = 0; i < n; ++i) {
    const double s = out.S(i);
    const double f = sliding_mode_.robust_term == RobustTerm::Saturation
                         ? std::clamp(s / delta, -1.0, 1.0)
                         : static_cast<double>((s > 0) - (s < 0));
    out.tau(i) += k1 * s + robust_sign * k2 * f;
  }
}

}  // namespace spacearm::control
