// Every parameter of every law in one settings struct, and the factory that builds a controller.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/ComputedTorqueController.h"
#include "control/Controller.h"
#include "control/ControllerKind.h"
#include "control/FuzzyGainScheduler.h"
#include "control/Gains.h"
#include "control/GjmRmrcController.h"
#include "control/PidController.h"
#include "control/Reference.h"
#include "control/SlidingModePidController.h"
#include "model/DemParameters.h"

namespace spacearm::control {

struct ControllerSettings {
  // One of controllerKinds(): fsmpid, smpid, pid, ctc, fsmpid-literal, gjm-rmrc.
  ControllerKind kind = ControllerKind::Fsmpid;
  SlidingModeParameters sliding_mode;  // k1, k2, delta, sat/sgn: fsmpid, smpid, fsmpid-literal
  LiteralReadingParameters literal;    // the printed lambdas and sign: fsmpid-literal
  FuzzySchedulerParameters fuzzy;      // fsmpid, fsmpid-literal
  // smpid: the centre of the ranges, K'_p = K'_d = 0.5, alpha = 2 (K_P = 8, K_D = 4, K_I = 8).
  FixedGainParameters smpid{NormalizedGains{0.5, 0.5, 2.0}, GainRanges{}, {}, {}, {}};
  PidParameters pid;             // K_P = 10, K_D = 4, K_I = 25/3
  ComputedTorqueParameters ctc;  // w = 4.5 rad/s: ctc (and gjm-rmrc's joint law when it is ctc)
  // gjm-rmrc: the joint law that tracks the task's resolved (q_d, dq_d, ddq_d), with its own
  // parameters above; one of jointLawKinds().
  ControllerKind rmrc_joint_law = ControllerKind::Ctc;
  // gjm-rmrc: the task, the arm as J* reads it and the initial pose (required for that kind).
  std::optional<GjmRmrcSettings> rmrc;
};

// The kinds makeController knows (open-loop is prescribed torque, handled by the simulation).
std::vector<ControllerKind> controllerKinds();

// Builds the law of settings.kind with its own model `estimate` (never the plant's) and one
// reference per active joint. Throws std::invalid_argument for open-loop, a wrong number of
// references, or invalid parameters.
std::unique_ptr<Controller> makeController(const ControllerSettings& settings,
                                           const model::DemParameters& estimate,
                                           std::vector<Reference> references);

}  // namespace spacearm::control
