// pid's Routh-Hurwitz condition on the plant's reduced inertia at the initial pose.
#include "tune/PidStability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/SignificantDigits.h"
#include "model/DemParameters.h"
#include "model/JointNames.h"
#include "model/ReducedDynamics.h"

namespace spacearm::tune {

namespace {

std::string number(double x) {
  return base::significantDigits(x);
}

}  // namespace

PidStability pidStability(const scenario::Scenario& sc) {
  const model::DemParameters dem = model::mapToDem(sc.system);
  const int n = dem.activeJointCount();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n && k < sc.initial.q.size(); ++k) q[k] = sc.initial.q[k];
  model::ReducedDynamics r(dem);
  computeReducedDynamics(dem, q, Eigen::VectorXd::Zero(n), r);
  // The joint furthest from the condition: the largest J K_I / (K_D K_P), each with its own gains
  // (with the same gains for all, the heaviest joint).
  PidStability s;
  const control::FixedGainParameters& gains = sc.control.pid.gains;
  double worst = -1;
  for (int k = 0; k < n; ++k) {
    const control::JointGains g = gains.gains(k);
    const double KDKP = g.KD * g.KP;
    const double ratio = KDKP > 0 ? r.M(k, k) * g.KI / KDKP : HUGE_VAL;
    if (ratio > worst || (ratio == worst && r.M(k, k) > s.inertia))
      worst = ratio, s.inertia = r.M(k, k), s.joint = k;
  }
  const control::JointGains g = gains.gains(s.joint);
  s.KP = g.KP, s.KD = g.KD, s.KI = g.KI;
  s.alpha = gains.normalizedOf(s.joint).alpha;
  s.alpha_needed = s.inertia * s.KP / (s.KD * s.KD);
  s.scale_needed = s.inertia * s.KI / (s.KD * s.KP);
  return s;
}

std::optional<std::string> pidStabilityWarning(const scenario::Scenario& sc) {
  const auto& c = sc.controllers;
  if (std::find(c.begin(), c.end(), control::ControllerKind::Pid) == c.end()) return std::nullopt;
  const PidStability s = pidStability(sc);
  if (s.stable()) return std::nullopt;
  return "pid's gains (K_P = " + number(s.KP) + ", K_D = " + number(s.KD) +
         ", K_I = " + number(s.KI) + ") cannot hold " + model::jointTitle(sc.system, s.joint) +
         ": its reduced inertia at the initial pose is M* = " + number(s.inertia) +
         " kg m^2, and J s^3 + K_D s^2 + K_P s + K_I is stable only if K_D K_P > J K_I (" +
         number(s.KD * s.KP) + " < " + number(s.inertia * s.KI) + "); alpha above " +
         number(s.alpha_needed) + " (now " + number(s.alpha) +
         "), or every gain scaled by more than " + number(s.scale_needed) +
         ", would meet it ([control] gain_scale = \"inertia\" scales the gains by each joint's M*, "
         "docs/tuning.md)";
}

}  // namespace spacearm::tune
