// The metrics of one closed-loop run (docs/metrics.md), from its full-rate trace.
#pragma once

#include <optional>
#include <vector>

#include "control/Reference.h"
#include "model/ManipulatorParameters.h"
#include "sim/TaskMetrics.h"
#include "sim/Trace.h"

namespace spacearm::sim {

struct JointMetrics {
  double iae = 0, ise = 0, itae = 0;
  // Worst reference edge or motion (before any disturbance): the excursion beyond its end value.
  std::optional<double> overshoot_pct;
  // 2 %, worst edge or motion, from its end; nullopt: never settled or none
  std::optional<double> settling_time_s;
  // max |e| over the last 10 % of the time since the last reference change (of any joint; a
  // motion's change ends with it)
  std::optional<double> steady_state_error_tail;
  // Along the reference's motion (a rest-to-rest kind): max |e| and RMS e while it moves;
  // nullopt without one (shown only for a run with one: RunMetrics::has_motions).
  std::optional<double> tracking_error_max, tracking_error_rms;
  double peak_torque = 0;  // max |controller torque| (as applied: clipped to a torque limit)
  // Against the joint's limits (nullopt: the joint has no such limit). The share of the run's
  // time with the commanded torque past the effort limit, |uc_j| > effort; the largest excess
  // of the angle below lower, above upper, and of |dq_j| above velocity (0: within).
  std::optional<double> saturated_share;
  std::optional<double> lower_excess, upper_excess, velocity_excess;
};

struct RunMetrics {
  std::vector<JointMetrics> joints;        // joint 2 first
  double effort = 0;                       // int tau^T tau dt (controller torque)
  double chattering = 0;                   // total variation of tau, reference jumps excluded
  double base_rotation_max = 0;            // max |base rotation| (rad) from the start attitude
  double base_rotation_final = 0;          // signed yaw change in planar runs, else the angle
  std::optional<double> disturbance_peak;  // max |e| after the onset
  std::optional<double> recovery_time_s;   // until |e| < 1e-3 rad for good (worst joint)
  double time_outside_boundary_s = 0;      // |S|_inf > delta
  // Of that time, the share during which V rises: dV/dt > rise_threshold_V (MetricsContext).
  std::optional<double> dV_rising_share;
  std::optional<double> dVM_rising_share;              // ... with dV_M/dt > rise_threshold_VM
  double rise_threshold_V = 0, rise_threshold_VM = 0;  // what "rises" meant (1/s times V's unit)
  bool has_limits = false;   // some joint has a limit: the joints' limit metrics are shown
  bool has_motions = false;  // some joint's reference moves (quintic, trapezoid, spline)
  // A run that follows an end-effector task (its trace has the task columns): those metrics.
  std::optional<TaskMetrics> task;
};

struct MetricsContext {
  std::vector<control::Reference> references;  // per joint
  std::optional<double> disturbance_onset;     // s
  double delta = 0.05;                         // boundary layer
  // A Lyapunov function rises where its rate exceeds this share of its largest value over the
  // run, per second: far above the rounding of a constant V (docs/metrics.md).
  double rise_per_second = 1e-6;
  // Per joint, the limits in force (the effort the one the torque is clipped to); empty: none.
  std::vector<model::JointLimits> limits;
  bool task_orientation = false;         // the end-effector task gives an orientation
  double task_damping_threshold = 0.05;  // its epsilon (EndEffectorTask::damping_threshold)
};

// `trace` must hold the closed-loop columns (see ClosedLoopTrace).
RunMetrics computeRunMetrics(const Trace& trace, const MetricsContext& context);

// The limit metrics of joint k (see JointMetrics) from the trace's uc (else u), q and dq columns.
void limitMetrics(const Trace& trace, int k, const model::JointLimits& limits, JointMetrics& jm);

}  // namespace spacearm::sim
