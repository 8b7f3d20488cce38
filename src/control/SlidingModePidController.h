// The sliding-mode-PID law of Eqs. (13-22) with fixed or fuzzy-scheduled gains (fsmpid, smpid).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "control/Controller.h"
#include "control/FuzzyGainScheduler.h"
#include "control/Gains.h"

namespace spacearm::control {

// The shape of the robust term k2 f(S): sat(S / delta) (Remark 3.2) or sgn(S) (chattering).
enum class RobustTerm { Saturation, Sign };

struct SlidingModeParameters {
  double k1 = 1.0;      // paper, Section 5 (k1 = I)
  double k2 = 0.1;      // paper, Section 5
  double delta = 0.05;  // boundary layer (reading: not given)
  RobustTerm robust_term = RobustTerm::Saturation;
  // Per active joint (empty: the value above for each): k1 S + k2 f(S) is a torque, so a heavier
  // joint needs larger k1, k2 for the same effect.
  std::vector<double> joint_k1, joint_k2, joint_delta;
};

// The printed reading (fsmpid-literal): dq_r = lambda1 dq_d + lambda2 e + lambda3 int e,
// ddq_r = lambda1 ddq_d + lambda2 de + lambda3 e, and the printed sign of the robust term.
struct LiteralReadingParameters {
  double lambda1 = 1e-6;
  double lambda2 = 1.0;
  double lambda3 = 1e-6;
  double robust_sign = -1.0;  // tau = ... + k1 S - k2 f(S)
};

// Where the gains come from: fixed (smpid), or one fuzzy scheduler per joint on (e_i, de_i).
using GainSchedule = std::variant<FixedGainParameters, FuzzySchedulerParameters>;

// tau = M* ddq_r + C* dq_r + k1 S + k2 f(S)                               (Eq. 18, reading)
// with S = K_D de + K_P e + z, dz = K_I e, and the Slotine-Li reference (reading)
// dq_r = dq_d + K_D^-1 (K_P e + z), ddq_r = ddq_d + K_D^-1 (K_P de + K_I e)  (Eqs. 19-20),
// so that S = K_D (dq_r - dq). The rates of scheduled K_P, K_D are neglected in ddq_r.
// M*, C* are those of the estimate the controller is given, at the measured (q, dq).
// With `literal` set, the printed reading instead; its integral state is then [z; int e]
// (size 2n), otherwise z (size n).
class SlidingModePidController : public ModelBasedController {
 public:
  SlidingModePidController(std::string name, const model::DemParameters& estimate,
                           std::vector<Reference> references,
                           const SlidingModeParameters& sliding_mode, const GainSchedule& gains,
                           std::optional<LiteralReadingParameters> literal = std::nullopt);

  std::string name() const override { return name_; }
  int integralStateSize() const override { return literal_ ? 2 * jointCount() : jointCount(); }
  void evaluate(const ControlInput& in, ControlOutput& out) override;

 private:
  std::string name_;
  SlidingModeParameters sliding_mode_;
  std::vector<JointGains> fixed_gains_;  // one per joint, empty with fuzzy gains
  std::vector<NormalizedGains> fixed_normalized_;
  Eigen::VectorXd k1_, k2_, delta_;             // per joint
  std::vector<FuzzyGainScheduler> schedulers_;  // one per joint, empty with fixed gains
  std::optional<LiteralReadingParameters> literal_;
};

}  // namespace spacearm::control
