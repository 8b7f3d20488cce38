// A made-up run for the claims audit's tests: a two-joint step run of the paper's system whose
// every number the test chooses.
#pragma once

#include <string>
#include <vector>

#include "study/Claims.h"

namespace spacearm::study::fixture {

// What a test chooses of a run; the rest is a well-behaved run (tiny steady-state error, no rise
// of V, the surface inside its boundary layer unless final_S says otherwise).
struct RunChoice {
  std::string controller = "fsmpid";
  bool exact = true;                      // the controller's model is the plant's (else 20 % off)
  std::vector<double> disturbance{0, 0};  // the final disturbance torque per joint
  std::vector<double> final_S{0, 0};      // the sliding surface at the end, per joint
  double k1 = 2.0, k2 = 0.1, delta = 0.05;
  double overshoot_pct = 2.0;  // every joint's
  double chattering = 10;
  double recovery_time_s = 3.0;  // given to a disturbed run only
};

inline AuditedRun auditedRun(const RunChoice& c) {
  AuditedRun r;
  r.case_name = "case";
  r.controller = control::controllerKindNamed(c.controller).value();
  r.exact_model = c.exact;
  r.model_error = c.exact ? 0.0 : 0.2;
  r.step_references = true;
  r.disturbance = c.disturbance;
  r.k1 = c.k1;
  r.k2 = c.k2;
  r.delta = c.delta;
  r.final_S = c.final_S;
  sim::JointMetrics j;
  j.steady_state_error_tail = 1e-9;
  j.overshoot_pct = c.overshoot_pct;
  r.metrics.joints = {j, j};
  r.metrics.chattering = c.chattering;
  r.metrics.dV_rising_share = 0.0;
  if (r.disturbed()) r.metrics.recovery_time_s = c.recovery_time_s;
  return r;
}

}  // namespace spacearm::study::fixture
