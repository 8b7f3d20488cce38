// The verdict of a run from its full-rate record and metrics: divergence bounds, then settling.
#include "sim/RunVerdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "base/SignificantDigits.h"
#include "model/JointNumbering.h"
#include "sim/Metrics.h"

namespace spacearm::sim {

namespace {

std::string jointName(int k) {
  return "joint " + model::jointLabel(k);
}

// The first sample where joint k's error passes its bound (or its rate is not finite), as a
// sentence; "" if none.
std::string divergence(const Trace& tr, int k, const DivergenceBounds& b) {
  const std::string j = model::jointLabel(k);
  const Series &t = tr.column("t"), &q = tr.column("q" + j), &dq = tr.column("dq" + j),
               &qd = tr.column("qd" + j), &e = tr.column("e" + j);
  if (t.empty()) return "";
  double span = 0;  // the largest move the reference asks for, from the start
  for (double r : qd) span = std::max(span, std::abs(r - q.front()));
  const double error_bound = std::max(b.error_factor * span, b.error_floor);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(std::abs(e[i]) <= error_bound))
      return jointName(k) + ": |e| = " + base::significantDigits(std::abs(e[i])) +
             " rad at t = " + base::significantDigits(t[i]) + " s, past " +
             base::significantDigits(error_bound) + " rad (" +
             base::significantDigits(b.error_factor) + " x its largest commanded move " +
             base::significantDigits(span) + " rad, at least " +
             base::significantDigits(b.error_floor) + " rad)";
    if (!std::isfinite(dq[i]))
      return jointName(k) + ": dq = " + base::significantDigits(dq[i]) +
             " at t = " + base::significantDigits(t[i]) + " s";
  }
  return "";
}

// The time of the last input change at or before the end: a reference edge of any joint (they
// are coupled; a motion's end, or the run's end while it moves) or the disturbance onset; the
// start without one.
double lastInputChange(const Series& t, const MetricsContext& cx) {
  double last = t.front();
  for (const auto& ref : cx.references)
    for (const auto& edge : ref.motions())
      if (edge.time <= t.back()) last = std::max(last, std::min(edge.end(), t.back()));
  if (cx.disturbance_onset && *cx.disturbance_onset <= t.back())
    last = std::max(last, *cx.disturbance_onset);
  return last;
}

// Growth without input: over the four quarters of the time since the last input change, joint
// k's peak |dq| grows by growth_ratio or more from the second quarter to the third and from the
// third to the fourth, passes growth_floor in the fourth, and its peak |e| does not fall in the
// fourth. As a sentence; "" if not.
std::string growth(const Trace& tr, int k, double since, const DivergenceBounds& b) {
  const std::string j = model::jointLabel(k);
  const Series &t = tr.column("t"), &dq = tr.column("dq" + j), &e = tr.column("e" + j);
  const double w = (t.back() - since) / 4;
  if (!(w > 0)) return "";
  double rate[4] = {0, 0, 0, 0}, error[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < since) continue;
    const int quarter = std::min(3, static_cast<int>((t[i] - since) / w));
    rate[quarter] = std::max(rate[quarter], std::abs(dq[i]));
    error[quarter] = std::max(error[quarter], std::abs(e[i]));
  }
  if (rate[3] > b.growth_floor && rate[2] >= b.growth_ratio * rate[1] &&
      rate[3] >= b.growth_ratio * rate[2] && error[3] >= error[2])
    return jointName(k) + ": |dq| peaks at " + base::significantDigits(rate[1]) + ", " +
           base::significantDigits(rate[2]) + ", " + base::significantDigits(rate[3]) +
           " rad/s over the last three quarters of the time since the " +
           "last input change (t = " + base::significantDigits(since) + " s), growing by " +
           base::significantDigits(b.growth_ratio) + " x or more each, with |e| not falling";
  return "";
}

// Whether joint k ends inside the band of its last edge or motion before `edge_end` (true
// without one).
bool endsInBand(const Trace& tr, int k, const control::Reference& ref, double edge_end) {
  // motions() returns its edges by value: keep the last one, not a pointer into the temporary.
  std::optional<control::ReferenceEdge> last;
  for (const auto& edge : ref.motions())
    if (edge.time < edge_end && edge.size() != 0) last = edge;
  const Series& q = tr.column("q" + model::jointLabel(k));
  if (!last || q.empty()) return true;
  return std::abs(q.back() - last->to) < 0.02 * std::abs(last->size());
}

// The limit flags: nullopt when no joint has the limit. The torque one reads the commanded
// torque (uc when the run clips it, else u): a clipped run is saturated where the law asked more.
void flagLimits(const Trace& tr, const std::vector<JointLimits>& limits, RunVerdict& v) {
  for (std::size_t k = 0; k < limits.size() && !tr.columns().empty(); ++k) {
    const int kk = static_cast<int>(k);
    const std::string j = model::jointLabel(kk);
    const JointLimits& l = limits[k];
    JointMetrics jm;
    limitMetrics(tr, kk, l, jm);
    if (l.effort) {
      const Series& uc = tr.indexOf("uc" + j) >= 0 ? tr.column("uc" + j) : tr.column("u" + j);
      double peak = 0;
      for (double u : uc) peak = std::max(peak, std::abs(u));
      const bool past = peak > *l.effort;
      v.torque_saturated = v.torque_saturated.value_or(false) || past;
      if (past)
        v.reasons.push_back(
            jointName(kk) + ": the controller asks up to " + base::significantDigits(peak) +
            " N m, past its effort limit " + base::significantDigits(*l.effort) + " N m, " +
            base::significantDigits(100 * jm.saturated_share.value_or(0)) + " % of the time");
    }
    if (!(l.lower || l.upper || l.velocity)) continue;
    std::vector<std::string> past;
    if (jm.lower_excess.value_or(0) > 0)
      past.push_back("angle " + base::significantDigits(*jm.lower_excess) +
                     " rad below its lower limit " + base::significantDigits(*l.lower) + " rad");
    if (jm.upper_excess.value_or(0) > 0)
      past.push_back("angle " + base::significantDigits(*jm.upper_excess) +
                     " rad above its upper limit " + base::significantDigits(*l.upper) + " rad");
    if (jm.velocity_excess.value_or(0) > 0)
      past.push_back("rate " + base::significantDigits(*jm.velocity_excess) +
                     " rad/s above its velocity limit " + base::significantDigits(*l.velocity) +
                     " rad/s");
    v.limit_exceeded = v.limit_exceeded.value_or(false) || !past.empty();
    for (const auto& p : past) v.reasons.push_back(jointName(kk) + ": " + p);
  }
}

// Settled or not settled from the metrics' edge responses (and, with a disturbance, the end).
void judgeSettling(const Trace& tr, const RunMetrics& m, const MetricsContext& cx, RunVerdict& v) {
  const double edge_end =
      cx.disturbance_onset ? *cx.disturbance_onset : std::numeric_limits<double>::infinity();
  bool any_edge = false, settled = true;
  double worst = 0;
  for (std::size_t k = 0; k < m.joints.size(); ++k) {
    const JointMetrics& jm = m.joints[k];
    if (!jm.overshoot_pct) continue;  // no edge with a response: nothing to settle
    any_edge = true;
    const int kk = static_cast<int>(k);
    if (!jm.settling_time_s) {
      settled = false;
      v.reasons.push_back(jointName(kk) + ": outside its 2 % band at the end of its window");
    } else if (cx.disturbance_onset && !endsInBand(tr, kk, cx.references[k], edge_end)) {
      settled = false;
      v.reasons.push_back(jointName(kk) +
                          ": settled before the disturbance, outside its band at "
                          "the end");
    } else {
      worst = std::max(worst, *jm.settling_time_s);
    }
  }
  if (!any_edge && cx.disturbance_onset) {
    // Holding against a disturbance: settled once the error is back for good (recovery_time_s).
    if (m.recovery_time_s) {
      v.verdict = Verdict::Settled;
      v.settling_time_s = m.recovery_time_s;
    } else {
      v.verdict = Verdict::NotSettled;
      v.reasons.push_back("not back under 1e-3 rad by the end after the disturbance");
    }
  } else if (!any_edge) {
    v.verdict = Verdict::Bounded;
    v.reasons.push_back("no reference edge to settle on; within the divergence bounds");
  } else if (settled) {
    v.verdict = Verdict::Settled;
    v.settling_time_s = worst;
  } else {
    v.verdict = Verdict::NotSettled;
  }
}

}  // namespace

RunVerdict judgeRun(bool ok, const std::string& failure, const Trace& tr,
                    const std::optional<RunMetrics>& metrics, const MetricsContext& cx,
                    const std::vector<JointLimits>& limits, const DivergenceBounds& bounds) {
  RunVerdict v;
  const bool has_rows = !tr.columns().empty() && tr.rowCount() > 0;
  std::vector<std::string> diverging;
  for (int k = 0; has_rows && k < static_cast<int>(cx.references.size()); ++k) {
    std::string d = divergence(tr, k, bounds);
    if (d.empty()) d = growth(tr, k, lastInputChange(tr.column("t"), cx), bounds);
    if (!d.empty()) diverging.push_back(d);
  }
  if (!ok) {
    v.verdict = Verdict::Failed;
    v.reasons.push_back(failure);
    for (const auto& d : diverging) v.reasons.push_back("before it stopped: " + d);
  } else if (!diverging.empty()) {
    v.verdict = Verdict::Diverging;
    v.reasons = diverging;
  } else if (metrics) {
    judgeSettling(tr, *metrics, cx, v);
  } else {
    v.verdict = Verdict::NotSettled;
    v.reasons.push_back("the run recorded fewer than two rows: nothing to judge");
  }
  if (has_rows) flagLimits(tr, limits, v);
  if (metrics && metrics->task && metrics->task->singular_time_s) {
    v.singular_time_s = metrics->task->singular_time_s;
    v.singular_sigma_min = metrics->task->sigma_min;
    v.reasons.push_back(
        "the task's Jacobian is singular from t = " + base::significantDigits(*v.singular_time_s) +
        " s: its smallest singular value falls to " +
        base::significantDigits(*v.singular_sigma_min) + ", below the damping threshold " +
        base::significantDigits(cx.task_damping_threshold) +
        ", and the damped inverse leaves the end effector's path");
  }
  return v;
}

RunVerdict openLoopVerdict(bool ok, const std::string& failure) {
  RunVerdict v;
  v.verdict = ok ? Verdict::OpenLoop : Verdict::Failed;
  v.reasons.push_back(ok ? "prescribed torques: no reference to settle on" : failure);
  return v;
}

std::string verdictText(Verdict v) {
  switch (v) {
    case Verdict::Settled:
      return "settled";
    case Verdict::NotSettled:
      return "not settled";
    case Verdict::Diverging:
      return "diverging";
    case Verdict::Bounded:
      return "bounded";
    case Verdict::Failed:
      return "failed";
    case Verdict::OpenLoop:
      return "open loop";
  }
  return "";
}

std::string verdictKey(Verdict v) {
  std::string s = verdictText(v);
  std::replace(s.begin(), s.end(), ' ', '-');
  return s;
}

std::string verdictSummary(const RunVerdict& v) {
  std::string s = verdictText(v.verdict);
  if (v.settling_time_s) s += " at " + base::significantDigits(*v.settling_time_s) + " s";
  if (v.torque_saturated.value_or(false)) s += ", saturated";
  if (v.limit_exceeded.value_or(false)) s += ", limits exceeded";
  if (v.singular_time_s)
    s += ", singular at t = " + base::significantDigits(*v.singular_time_s) +
         " s (sigma_min = " + base::significantDigits(v.singular_sigma_min.value_or(0)) + ")";
  return s;
}

}  // namespace spacearm::sim
