// The captions of a closed-loop run's figures.
#include "report/figures/RunFigureCaptions.h"

#include "control/ControllerKind.h"
#include "report/figures/PathFigures.h"
#include "report/figures/ScalarFigures.h"

namespace spacearm::report {

namespace {

// "the step case under fsmpid" (what is known of the run), for sentences.
std::string runPhrase(const RunInfo& info) {
  std::string run = info.case_name.empty() ? "this run" : "the " + info.case_name + " case";
  if (!info.controller.empty()) run += " under " + info.controller;
  return run;
}

}  // namespace

std::string gainsCaption(const RunInfo& info) {
  return "Fig. 8: the gains K_P, K_D and K_I of each active joint over time, in " +
         runPhrase(info) + " (fixed for the baselines, set by the fuzzy scheduler for fsmpid).";
}

std::string trajectoryCaption(const RunInfo& info) {
  return "Fig. 9: desired (dashed) and actual joint angles of each active joint in " +
         runPhrase(info) + ", reference edges marked.";
}

std::string errorCaption(const RunInfo& info) {
  return "Fig. 10: joint angle error e = q_d - q of each active joint in " + runPhrase(info) + ".";
}

std::string torqueCaption(const RunInfo& info) {
  const bool open_loop =
      control::controllerKindNamed(info.controller) == control::ControllerKind::OpenLoop;
  return std::string("Fig. 11: ") +
         (open_loop ? "the prescribed torque" : "the controller's torque u") +
         " of each active joint in " + runPhrase(info) +
         (info.disturbance_onset
              ? ", with the disturbance torque d and its onset marked (the joint gets u + d)."
              : ".");
}

std::string slidingSurfaceCaption(const RunInfo& info) {
  return "Fig. 12: sliding surfaces S in " + runPhrase(info) +
         ", the boundary layer |S| <= delta = " + sim::formatNumber(info.delta) +
         " rad/s shaded; the last panel shows |S| on a log axis against delta.";
}

std::string lyapunovCaption(const RunInfo& info) {
  return "Fig. 13: the paper's V = 1/2 S^T S (Eq. 44) and the inertia-weighted V_M = "
         "1/2 s^T M* s in " +
         runPhrase(info) + ", on log axes (where V is 0 nothing is drawn).";
}

std::string lyapunovRateCaption(const RunInfo& info) {
  return "Fig. 14: dV/dt and dV_M/dt in " + runPhrase(info) +
         " on symmetric-log axes (linear near 0, logarithmic beyond), the intervals where "
         "each rises shaded: the rate above 10\u207b\u2076 of the function's largest value per "
         "second, as the rising-share metrics count it (below, the rounding of a constant V).";
}

std::string disturbanceCaption(const RunInfo& info) {
  return "Fig. 15: disturbance rejection in " + runPhrase(info) +
         ": joint angle errors from 2 s before the disturbance onset (marked) to the end.";
}

std::string baseAttitudeCaption(const RunInfo& info) {
  return "Base attitude (yaw) over time in " + runPhrase(info) +
         ": the free-floating base turns while the arm moves.";
}

std::string endEffectorPathCaption(const RunInfo& info) {
  return "End-effector path in the inertial x-y plane in " + runPhrase(info) + ", equal scales.";
}

std::string phasePortraitCaption(const RunInfo& info) {
  return "Phase portraits (e, de/dt) of each active joint in " + runPhrase(info) +
         " over the fuzzy rule grid (term centres -1 + k/3).";
}

std::string externalWrenchCaption(const RunInfo& info) {
  return "External wrenches in " + runPhrase(info) +
         ": force and torque on each body that has one, in the inertial frame (unseen by the "
         "controller; the centre of mass moves as F / M).";
}

std::string endEffectorErrorCaption(const RunInfo& info) {
  return "End-effector error in " + runPhrase(info) +
         ": the distance |x_d - x| from the task's desired point (and the orientation error "
         "when the task sets one), and the base's angular rate |w_b|, the reaction that "
         "reaction null-space motion keeps at zero.";
}

std::string drawnFigureCaption(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (which == RunFigure::BaseAttitude && baseTilts(trace)) {
    return "Base attitude over time in " + runPhrase(info) +
           ": its rotation angle 2 acos|q_w| and its z-y-x (yaw, then pitch, then roll) angles "
           "from the quaternion; the base tilts out of the x-y plane.";
  }
  const std::string task =
      trace.indexOf("ee_d_x") >= 0 ? " Dashed: the task's desired path, its target crossed." : "";
  if (which == RunFigure::EndEffectorPath && eeLeavesPlane(trace)) {
    return "End-effector path in " + runPhrase(info) +
           " projected on the x-y, x-z and y-z planes, equal scales: it leaves the x-y plane." +
           task;
  }
  if (which == RunFigure::EndEffectorPath && !task.empty())
    return figureCaption(which, info) + task;
  return figureCaption(which, info);
}

}  // namespace spacearm::report
