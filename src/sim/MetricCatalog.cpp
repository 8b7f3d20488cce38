// The catalogue of run metrics (RunMetrics.h computes them; docs/metrics.md defines them fully).
#include "sim/MetricCatalog.h"

#include <stdexcept>

namespace spacearm::sim {

const std::vector<MetricEntry>& metricCatalog() {
  static const std::vector<MetricEntry> catalog = {
      {"iae", "integral of absolute error", "rad s", "int |e_j| dt over the run", true},
      {"ise", "integral of squared error", "rad^2 s", "int e_j^2 dt over the run", true},
      {"itae", "integral of time-weighted absolute error", "rad s^2", "int t |e_j| dt over the run",
       true},
      {"overshoot_pct", "overshoot", "%",
       "worst reference edge's excursion beyond the new value, in % of the edge's size", true},
      {"settling_time_s", "settling time", "s",
       "worst reference edge's time to stay within 2 % of its size (null: never settles)", true},
      {"steady_state_error_tail", "steady-state error", "rad",
       "max |e_j| over the last 10 % of the time since the last reference change", true},
      {"peak_torque", "peak torque", "N m", "max |u_j|, the controller's torque", true},
      {"effort", "control effort", "N^2 m^2 s", "int u^T u dt, the controller's torque", false},
      {"chattering", "chattering", "N m",
       "total variation of the controller torque, reference jumps left out", false},
      {"base_rotation_max", "largest base rotation", "rad",
       "max rotation of the base from its start attitude", false},
      {"base_rotation_final", "final base rotation", "rad",
       "the base rotation at the end (signed yaw change in planar runs)", false},
      {"disturbance_peak", "disturbance peak error", "rad",
       "max |e_j| over joints after the disturbance onset (null: no disturbance)", false},
      {"recovery_time_s", "recovery time", "s",
       "from the onset until |e_j| < 1e-3 rad for good, worst joint (null: none or never)", false},
      {"time_outside_boundary_s", "time outside the boundary layer", "s",
       "time during which max_j |S_j| > delta", false},
      {"dV_rising_share", "share with V rising", "",
       "of the time outside the boundary layer, the share with dV/dt > 1e-6 max V per second",
       false},
      {"dVM_rising_share", "share with V_M rising", "",
       "of the time outside the boundary layer, the share with dV_M/dt > 1e-6 max V_M per second",
       false},
  };
  return catalog;
}

const std::vector<MetricEntry>& limitMetricCatalog() {
  static const std::vector<MetricEntry> catalog = {
      {"saturated_share", "share of time saturated", "",
       "share of the run with the commanded |u_c,j| past the effort limit (the torque clipped)",
       true},
      {"lower_excess", "largest excess below the lower limit", "rad",
       "max (lower_j - q_j), 0 when q_j stays at or above it", true},
      {"upper_excess", "largest excess above the upper limit", "rad",
       "max (q_j - upper_j), 0 when q_j stays at or below it", true},
      {"velocity_excess", "largest excess of the velocity limit", "rad/s",
       "max (|dq_j| - velocity_j), 0 when |dq_j| stays within it", true},
  };
  return catalog;
}

const std::vector<MetricEntry>& trackingMetricCatalog() {
  static const std::vector<MetricEntry> catalog = {
      {"tracking_error_max", "largest tracking error", "rad",
       "max |e_j| while the reference moves (a quintic, trapezoid or spline)", true},
      {"tracking_error_rms", "RMS tracking error", "rad",
       "root mean square of e_j while the reference moves", true},
  };
  return catalog;
}

const std::vector<MetricEntry>& taskMetricCatalog() {
  static const std::vector<MetricEntry> catalog = {
      {"ee_error_final", "final end-effector error", "m",
       "|p_E - p_E,d| at the end: the plant's end effector against the task's position", false},
      {"ee_error_max", "largest end-effector error", "m", "max |p_E - p_E,d| over the run", false},
      {"ee_error_rms", "RMS end-effector error", "m",
       "root mean square of |p_E - p_E,d| over the run", false},
      {"ee_rotation_error_final", "final end-effector orientation error", "rad",
       "the angle from the end effector's orientation to the task's at the end (null: no "
       "orientation given)",
       false},
      {"ee_rotation_error_max", "largest end-effector orientation error", "rad",
       "max of that angle over the run (null: no orientation given)", false},
      {"base_rate_max", "largest base angular rate", "rad/s", "max |w_0|, the base's angular speed",
       false},
      {"gjm_sigma_min", "smallest singular value of the task Jacobian", "1",
       "min over the run of the smallest singular value of the matrix gjm-rmrc inverts (J*'s task "
       "rows, or J* P for rns); below the damping threshold (0.05) the run is singular",
       false},
  };
  return catalog;
}

const MetricEntry* findMetric(const std::string& key) {
  for (const auto* catalog :
       {&metricCatalog(), &trackingMetricCatalog(), &limitMetricCatalog(), &taskMetricCatalog()})
    for (const MetricEntry& e : *catalog)
      if (key == e.key) return &e;
  return nullptr;
}

std::optional<double> jointMetricValue(const JointMetrics& j, const std::string& key) {
  if (key == "iae") return j.iae;
  if (key == "ise") return j.ise;
  if (key == "itae") return j.itae;
  if (key == "overshoot_pct") return j.overshoot_pct;
  if (key == "settling_time_s") return j.settling_time_s;
  if (key == "steady_state_error_tail") return j.steady_state_error_tail;
  if (key == "peak_torque") return j.peak_torque;
  if (key == "tracking_error_max") return j.tracking_error_max;
  if (key == "tracking_error_rms") return j.tracking_error_rms;
  if (key == "saturated_share") return j.saturated_share;
  if (key == "lower_excess") return j.lower_excess;
  if (key == "upper_excess") return j.upper_excess;
  if (key == "velocity_excess") return j.velocity_excess;
  throw std::logic_error("no joint metric " + key);
}

std::optional<double> runMetricValue(const RunMetrics& m, const std::string& key) {
  if (key == "effort") return m.effort;
  if (key == "chattering") return m.chattering;
  if (key == "base_rotation_max") return m.base_rotation_max;
  if (key == "base_rotation_final") return m.base_rotation_final;
  if (key == "disturbance_peak") return m.disturbance_peak;
  if (key == "recovery_time_s") return m.recovery_time_s;
  if (key == "time_outside_boundary_s") return m.time_outside_boundary_s;
  if (key == "dV_rising_share") return m.dV_rising_share;
  if (key == "dVM_rising_share") return m.dVM_rising_share;
  if (key.rfind("ee_", 0) == 0 || key == "base_rate_max" || key == "gjm_sigma_min") {
    if (!m.task) return std::nullopt;
    const TaskMetrics& t = *m.task;
    if (key == "ee_error_final") return t.ee_error_final;
    if (key == "ee_error_max") return t.ee_error_max;
    if (key == "ee_error_rms") return t.ee_error_rms;
    if (key == "ee_rotation_error_final") return t.ee_rotation_error_final;
    if (key == "ee_rotation_error_max") return t.ee_rotation_error_max;
    if (key == "base_rate_max") return t.base_rate_max;
    if (key == "gjm_sigma_min") return t.sigma_min;
  }
  throw std::logic_error("no run metric " + key);
}

}  // namespace spacearm::sim
