// The metrics of one closed-loop run (docs/metrics.md), from its full-rate trace.
#pragma once

#include <optional>
#include <vector>

#include "control/Reference.h"
#include "sim/Trace.h"

namespace spacearm::sim {

struct JointMetrics {
  double iae = 0, ise = 0, itae = 0;
  std::optional<double> overshoot_pct;       // worst reference edge (before any disturbance)
  std::optional<double> settling_time_s;     // 2 %, worst edge; nullopt: never settled or no edge
  std::optional<double> steady_state_error;  // max |e| over the last 5 s
  double peak_torque = 0;                    // max |controller torque|
};

struct RunMetrics {
  std::vector<JointMetrics> joints;          // joint 2 first
  double effort = 0;                         // int tau^T tau dt (controller torque)
  double chattering = 0;                     // total variation of tau, reference jumps excluded
  double base_rotation_max = 0;              // max |base rotation| (rad) from the start attitude
  double base_rotation_final = 0;            // signed yaw change in planar runs, else the angle
  std::optional<double> disturbance_peak;    // max |e| after the onset
  std::optional<double> recovery_time_s;     // until |e| < 1e-3 rad for good (worst joint)
  double time_outside_boundary_s = 0;        // |S|_inf > delta
  std::optional<double> dV_positive_share;   // of that time, the share with dV/dt > 0
  std::optional<double> dVM_positive_share;  // ... with dV_M/dt > 0
};

struct MetricsContext {
  std::vector<control::Reference> references;  // per joint
  std::optional<double> disturbance_onset;     // s
  double delta = 0.05;                         // boundary layer
};

// `trace` must hold the closed-loop columns (see ClosedLoopTrace).
RunMetrics computeRunMetrics(const Trace& trace, const MetricsContext& context);

}  // namespace spacearm::sim
