// Assembles the run metrics from the per-signal functions of Metrics.h.
#include "sim/RunMetrics.h"

#include <algorithm>
#include <cmath>

#include "model/JointNumbering.h"
#include "sim/Metrics.h"

namespace spacearm::sim {

namespace {

// Base rotation over time: the signed, unwrapped yaw change when the motion stays planar (the
// quaternion's x, y parts stay ~0), else the rotation angle from the start attitude.
std::vector<double> baseRotation(const Trace& tr) {
  const auto &w = tr.column("base_qw"), &x = tr.column("base_qx"), &y = tr.column("base_qy"),
             &z = tr.column("base_qz"), &yaw = tr.column("base_yaw");
  bool planar = true;
  for (std::size_t i = 0; i < w.size(); ++i)
    planar = planar && std::abs(x[i]) < 1e-9 && std::abs(y[i]) < 1e-9;
  std::vector<double> r(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (planar) {
      r[i] = yaw[i] - yaw[0];
    } else {
      const double dot = w[i] * w[0] + x[i] * x[0] + y[i] * y[0] + z[i] * z[0];
      r[i] = 2 * std::acos(std::min(1.0, std::abs(dot)));
    }
  }
  return r;
}

}  // namespace

void limitMetrics(const Trace& tr, int k, const model::JointLimits& l, JointMetrics& jm) {
  const std::string j = model::jointLabel(k);
  const Series &t = tr.column("t"), &q = tr.column("q" + j), &dq = tr.column("dq" + j);
  const Series& uc = tr.indexOf("uc" + j) >= 0 ? tr.column("uc" + j) : tr.column("u" + j);
  const double duration = t.empty() ? 0 : t.back() - t.front();
  if (l.effort) {
    const double time =
        durationWherePositive(t, [&](std::size_t i) { return std::abs(uc[i]) - *l.effort; });
    jm.saturated_share = duration > 0 ? time / duration : 0.0;
  }
  auto excess = [&](const Series& x, auto past) {
    double worst = 0;
    for (double v : x) worst = std::max(worst, past(v));
    return worst;
  };
  if (l.lower) jm.lower_excess = excess(q, [&](double v) { return *l.lower - v; });
  if (l.upper) jm.upper_excess = excess(q, [&](double v) { return v - *l.upper; });
  if (l.velocity)
    jm.velocity_excess = excess(dq, [&](double v) { return std::abs(v) - *l.velocity; });
}

namespace {

// The tracking metrics of joint k over its reference's motions (the worst one): has_motions
// set when it has one.
void trackMotions(const Series& t, const Series& e, const control::Reference& ref, JointMetrics& jm,
                  bool& has_motions) {
  for (const auto& motion : ref.motions()) {
    if (!(motion.duration > 0)) continue;
    has_motions = true;
    const auto r = trackingError(t, e, motion.time, motion.end());
    if (!r) continue;
    jm.tracking_error_max = std::max(jm.tracking_error_max.value_or(0), r->max_abs);
    jm.tracking_error_rms = std::max(jm.tracking_error_rms.value_or(0), r->rms);
  }
}

// Every reference jump, and every step of a reference's acceleration (a trapezoid's phase
// changes, a spline's ends): a torque jump there is not chattering.
std::vector<double> referenceBreakpoints(const MetricsContext& cx) {
  std::vector<double> out;
  for (const auto& ref : cx.references)
    for (const double time : ref.breakpoints()) out.push_back(time);
  return out;
}

// The last reference change at or before `end` (the joints are coupled: any joint's): a jump's
// time, a motion's end (or `end` while it moves); `start` without one.
double lastReferenceChange(const MetricsContext& cx, double start, double end) {
  double last = start;
  for (const auto& ref : cx.references)
    for (const auto& motion : ref.motions())
      if (motion.time <= end) last = std::max(last, std::min(motion.end(), end));
  return last;
}

}  // namespace

RunMetrics computeRunMetrics(const Trace& tr, const MetricsContext& cx) {
  RunMetrics m;
  const Series& t = tr.column("t");
  const int n = static_cast<int>(cx.references.size());
  const double end = t.empty() ? 0 : t.back();
  const double edge_end = cx.disturbance_onset ? *cx.disturbance_onset : end;

  const std::vector<double> jumps = referenceBreakpoints(cx);
  const double last_change = lastReferenceChange(cx, t.empty() ? 0 : t.front(), end);
  std::vector<Series> u(n);
  std::vector<const Series*> S(n);
  for (int k = 0; k < n; ++k) {
    const std::string j = model::jointLabel(k);
    const Series &q = tr.column("q" + j), &e = tr.column("e" + j);
    S[k] = &tr.column("S" + j);
    u[k] = tr.column("u" + j);

    JointMetrics jm;
    jm.iae = integralAbsoluteError(t, e);
    jm.ise = integralSquaredError(t, e);
    jm.itae = integralTimeAbsoluteError(t, e);
    std::vector<control::ReferenceEdge> edges;
    for (const auto& edge : cx.references[k].motions())
      if (edge.time < edge_end) edges.push_back(edge);
    if (auto w = worstEdgeResponse(t, q, edges, edge_end)) {
      jm.overshoot_pct = w->worst.overshoot_percent;
      jm.settling_time_s = w->worst.settling_time;
    }
    trackMotions(t, e, cx.references[k], jm, m.has_motions);
    jm.steady_state_error_tail = tailError(t, e, last_change, 0.1);
    jm.peak_torque = peakAbs(u[k]);
    if (k < static_cast<int>(cx.limits.size()) && cx.limits[k].any()) {
      limitMetrics(tr, k, cx.limits[k], jm);
      m.has_limits = true;
    }
    m.joints.push_back(jm);

    m.chattering += totalVariation(t, u[k], jumps);
    if (cx.disturbance_onset) {
      const auto peak = peakAbsAfter(t, e, *cx.disturbance_onset);
      if (peak) m.disturbance_peak = std::max(m.disturbance_peak.value_or(0), *peak);
    }
  }
  m.effort = controlEffort(t, u);

  if (cx.disturbance_onset) {
    std::optional<double> worst = 0.0;
    for (int k = 0; k < n && worst; ++k) {
      const auto r =
          recoveryTime(t, tr.column("e" + model::jointLabel(k)), *cx.disturbance_onset, 1e-3);
      worst = r ? std::optional<double>(std::max(*worst, *r)) : std::nullopt;
    }
    m.recovery_time_s = worst;
  }

  const std::vector<double> rot = baseRotation(tr);
  for (double r : rot) m.base_rotation_max = std::max(m.base_rotation_max, std::abs(r));
  m.base_rotation_final = rot.empty() ? 0 : rot.back();

  m.task = computeTaskMetrics(tr, cx.task_orientation, cx.task_damping_threshold);

  const Series &dV = tr.column("dV"), &dVM = tr.column("dVM");
  // Margins, linear between samples: how far max_j |S_j| is above delta, a rate above its
  // threshold.
  auto outside = [&](std::size_t i) {
    double s = 0;
    for (int k = 0; k < n; ++k) s = std::max(s, std::abs((*S[k])[i]));
    return s - cx.delta;
  };
  m.time_outside_boundary_s = durationWherePositive(t, outside);
  m.rise_threshold_V = cx.rise_per_second * peakAbs(tr.column("V"));
  m.rise_threshold_VM = cx.rise_per_second * peakAbs(tr.column("VM"));
  m.dV_rising_share = shareOfDurationWherePositive(
      t, outside, [&](std::size_t i) { return dV[i] - m.rise_threshold_V; });
  m.dVM_rising_share = shareOfDurationWherePositive(
      t, outside, [&](std::size_t i) { return dVM[i] - m.rise_threshold_VM; });
  return m;
}

}  // namespace spacearm::sim
