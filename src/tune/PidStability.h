// Whether pid's fixed gains can hold the arm's heaviest joint: the Routh-Hurwitz condition of a
// joint of inertia J under tau = K_D de + K_P e + K_I int e (docs/tuning.md).
#pragma once

#include <optional>
#include <string>

#include "scenario/Scenario.h"

namespace spacearm::tune {

// J s^3 + K_D s^2 + K_P s + K_I (the closed loop of one joint, the others held) is stable if and
// only if K_D K_P > J K_I. J is a diagonal entry of the plant's reduced inertia M* at the initial
// pose: of the joint furthest from the condition with its own gains (the heaviest joint when every
// joint has the same gains).
struct PidStability {
  double inertia = 0;  // J = M*_jj of that joint (kg m^2)
  int joint = 0;       // which joint (index, 0 = joint 2)
  double KP = 0, KD = 0, KI = 0, alpha = 0;
  // The condition holds for alpha > alpha_needed = J K_P / K_D^2 (K_P, K_D kept), or with every
  // gain scaled by c > scale_needed = J K_I / (K_D K_P) (alpha kept).
  double alpha_needed = 0, scale_needed = 0;
  bool stable() const { return KD * KP > inertia * KI; }
};

// The condition for `sc`'s pid gains on its plant (sc.system, not the controller's estimate).
PidStability pidStability(const scenario::Scenario& sc);

// A warning for a scenario that runs pid with gains that break the condition, naming the alpha
// and the gain scale that would meet it; none when pid is not run or the condition holds.
std::optional<std::string> pidStabilityWarning(const scenario::Scenario& sc);

}  // namespace spacearm::tune
