// The claims and the rules that give each its verdict from the measured numbers.
#include "study/Claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "model/JointNumbering.h"

namespace spacearm::study {

namespace {

std::string num(double x, const char* fmt = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// Errors below this are at the integrator's noise level in the paper's cases (ctc's final error
// moves from 4e-11 to 2e-13 rad between accuracies 1e-10 and 1e-12): cited as a bound, not a
// number, since only numbers that move by at most 1 % between the two are evidence.
constexpr double kErrorFloor = 1e-6;  // rad

std::string errorText(double x) {
  return x < kErrorFloor ? std::string("below 1e-6 rad") : num(x) + " rad";
}

using Kind = control::ControllerKind;
using RunFilter = std::function<bool(const AuditedRun&)>;

bool anyCase(const AuditedRun&) {
  return true;
}
// The set-point cases: steps and no disturbance (the paper's step case and its uncertain
// variant); the exact-model ones among them.
bool stepCase(const AuditedRun& r) {
  return r.step_references && !r.disturbed();
}
bool exactStepCase(const AuditedRun& r) {
  return stepCase(r) && r.exact_model;
}
bool uncertainCase(const AuditedRun& r) {
  return !r.exact_model;
}
bool disturbanceCase(const AuditedRun& r) {
  return r.exact_model && r.disturbed();
}

// The largest of a metric over the runs of `controller` that pass `filter`: NaN when none does,
// infinity when one of them has no value (e.g. never settled).
double worst(const std::vector<AuditedRun>& runs, control::ControllerKind controller,
             const RunFilter& filter,
             const std::function<std::vector<std::optional<double>>(const sim::RunMetrics&)>& of) {
  double w = NAN;
  for (const auto& r : runs) {
    if (r.controller != controller || !filter(r)) continue;
    for (const auto& v : of(r.metrics)) {
      if (!v) return INFINITY;
      w = std::isnan(w) ? *v : std::max(w, *v);
    }
  }
  return w;
}

auto jointMetric(std::optional<double> sim::JointMetrics::*field) {
  return [field](const sim::RunMetrics& m) {
    std::vector<std::optional<double>> v;
    for (const auto& j : m.joints) v.push_back(j.*field);
    return v;
  };
}
auto runMetric(std::optional<double> sim::RunMetrics::*field) {
  return [field](const sim::RunMetrics& m) { return std::vector<std::optional<double>>{m.*field}; };
}
auto runValue(double sim::RunMetrics::*field) {
  return [field](const sim::RunMetrics& m) { return std::vector<std::optional<double>>{m.*field}; };
}

const AuditedRun* first(const std::vector<AuditedRun>& runs, control::ControllerKind controller,
                        const RunFilter& filter) {
  for (const auto& r : runs)
    if (r.controller == controller && filter(r)) return &r;
  return nullptr;
}

bool measured(std::initializer_list<double> xs) {
  return std::none_of(xs.begin(), xs.end(), [](double x) { return std::isnan(x); });
}

// What the sliding surface did under the disturbance, from the run's own end state: with
// k1 S + k2 sat(S/delta) = -d at rest, S settles outside the boundary layer when |d| > k2.
std::string slidingSurfaceUnderDisturbance(const AuditedRun& r) {
  for (std::size_t j = 0; j < r.final_S.size() && j < r.disturbance.size(); ++j) {
    const double d = r.disturbance[j];
    if (d == 0) continue;
    const double S = r.final_S[j];
    const std::string joint = model::jointLabel(j);
    if (std::abs(S) <= r.delta)
      return " S" + joint + " ends inside the boundary layer (" + num(S) +
             ", delta = " + num(r.delta) + "): the sliding mode holds under the disturbance.";
    const double predicted = -(d - std::copysign(r.k2, d)) / r.k1;
    return " S" + joint + " ends at " + num(S) +
           ", outside the boundary layer (delta = " + num(r.delta) +
           "), where k1 S + k2 = -d gives -(" + num(d) + " - " + num(r.k2) + ")/" + num(r.k1) +
           " = " + num(predicted) +
           ": the sliding term alone does not reject the disturbance; the error returns to zero "
           "through the integral term.";
  }
  return "";
}

// Section 4's claim on the study's evidence: the oscillation (overshoot) and the smoothness
// (chattering) of fsmpid against the centre gains and against the best fixed gains the tuner
// found under fsmpid's own peak torque, in every tuned case; IAE cited beside them.
Claim fuzzyTuningClaim(const RobustnessClaimsEvidence& e) {
  std::vector<std::string> cases;
  for (const auto& c : e.comparisons)
    if (std::find(cases.begin(), cases.end(), c.case_name) == cases.end())
      cases.push_back(c.case_name);
  bool centre_overshoot = true, both_all = true;
  std::string text, lost, lost_centre;
  for (const auto& name : cases) {
    std::string line;
    for (const char* key : {"overshoot_pct", "chattering", "iae"}) {
      const MetricComparison* m = nullptr;
      for (const auto& c : e.comparisons)
        if (c.case_name == name && std::string(c.metric.key) == key) m = &c;
      if (!m) continue;
      const bool judged = std::string(key) != "iae";
      const bool over_centre = m->beats == Beats::Both || m->beats == Beats::CentreOnly;
      const bool over_tuned = m->beats == Beats::Both || m->beats == Beats::TunedOnly;
      if (judged) {
        if (std::string(key) == "overshoot_pct") centre_overshoot = centre_overshoot && over_centre;
        both_all = both_all && over_centre && over_tuned;
        if (!over_tuned) lost += (lost.empty() ? "" : ", ") + name + " " + m->metric.name;
        if (!over_centre)
          lost_centre += (lost_centre.empty() ? "" : ", ") + name + " " + m->metric.name;
      }
      line += (line.empty() ? "" : "; ") + std::string(m->metric.name) + " " + num(m->fsmpid) +
              " vs " + num(m->centre) + " (centre) and " + num(m->tuned) + " (tuned)";
    }
    if (std::find_if(e.comparisons.begin(), e.comparisons.end(), [&](const MetricComparison& c) {
          return c.case_name == name && std::string(c.metric.key) == "overshoot_pct";
        }) == e.comparisons.end())
      centre_overshoot = false;  // no overshoot to judge in that case
    text += " " + name + ": " + line + ".";
  }
  const Verdict v = both_all           ? Verdict::Holds
                    : centre_overshoot ? Verdict::HoldsWithCaveat
                                       : Verdict::DoesNotHold;
  return {
      "Section 4: fuzzy tuning of the PID-like surface avoids the oscillation of high fixed "
      "gains and gives a smoother response.",
      "fsmpid against the same law with fixed gains: the centre of the gain ranges, and the "
      "gains tuned per case (least IAE with no joint's peak torque above fsmpid's; a budget of " +
          std::to_string(e.tune_evaluations) + " runs; see Robustness and tuning)." + text +
          (lost_centre.empty()
               ? std::string()
               : " The centre gains match or beat fsmpid on: " + lost_centre + ".") +
          (lost.empty() ? std::string()
                        : " The tuned fixed gains match or beat fsmpid on: " + lost + "."),
      v};
}

}  // namespace

bool AuditedRun::disturbed() const {
  return std::any_of(disturbance.begin(), disturbance.end(), [](double d) { return d != 0; });
}

std::string toString(Verdict v) {
  switch (v) {
    case Verdict::Holds:
      return "holds";
    case Verdict::HoldsWithCaveat:
      return "holds with caveat";
    case Verdict::DoesNotHold:
      return "does not hold";
  }
  return "?";
}

std::string badgeClass(Verdict v) {
  switch (v) {
    case Verdict::Holds:
      return "holds";
    case Verdict::HoldsWithCaveat:
      return "caveat";
    case Verdict::DoesNotHold:
      return "fails";
  }
  return "?";
}

std::vector<Claim> auditClaims(const std::vector<AuditedRun>& all_runs,
                               const ModelClaimsEvidence& model,
                               const std::optional<RobustnessClaimsEvidence>& robustness) {
  std::vector<AuditedRun> runs;
  const bool paper = std::any_of(all_runs.begin(), all_runs.end(),
                                 [](const AuditedRun& r) { return r.paper_system; });
  for (const auto& r : all_runs)
    if (r.paper_system || !paper) runs.push_back(r);
  std::vector<Claim> claims;
  using V = Verdict;

  if (model.equivalence_max_dq) {
    const double dq = *model.equivalence_max_dq;
    claims.push_back(
        {"Section 2: the DEM is dynamically equivalent to the free-floating manipulator: same "
         "torques and initial conditions give the same joint trajectories.",
         "Open loop, 20 s: largest joint-angle difference " + num(dq) + " rad, end effector " +
             num(model.equivalence_max_dee.value_or(NAN)) +
             " m (Simbody, both plants integrated separately).",
         dq < 1e-8 ? V::Holds : V::DoesNotHold});
  }

  const auto sse_of = jointMetric(&sim::JointMetrics::steady_state_error_tail);
  const auto os_of = jointMetric(&sim::JointMetrics::overshoot_pct);
  const double sse = worst(runs, Kind::Fsmpid, anyCase, sse_of);
  const double os = worst(runs, Kind::Fsmpid, stepCase, os_of);
  if (measured({sse, os})) {
    const bool overshoots = os > 5;
    claims.push_back(
        {"Abstract, Section 6: fuzzy sliding-mode-PID control gives tracking with zero error.",
         "fsmpid, every case: steady-state error (max |e| over the last 10 % of the time since "
         "the last reference change) " +
             errorText(sse) +
             (overshoots ? "; but the step response overshoots by up to " + num(os, "%.1f") +
                               " % (with no gravity or friction the integral of K_I e over a "
                               "step must vanish)."
                         : "; step-response overshoot at most " + num(os, "%.1f") + " %."),
         sse < 1e-4 ? (overshoots ? V::HoldsWithCaveat : V::Holds) : V::DoesNotHold});
  }

  const double sse_unc = worst(runs, Kind::Fsmpid, uncertainCase, sse_of);
  double model_error = 0;
  for (const auto& r : runs)
    if (r.controller == Kind::Fsmpid && uncertainCase(r))
      model_error = std::max(model_error, r.model_error);
  const double rec =
      worst(runs, Kind::Fsmpid, disturbanceCase, runMetric(&sim::RunMetrics::recovery_time_s));
  // Each part of the evidence the report has: an uncertain model, a disturbance, the sweep; the
  // claim holds when every part does.
  const bool swept = robustness && robustness->runs > 0;
  if (!std::isnan(sse_unc) || !std::isnan(rec) || swept) {
    std::vector<std::string> parts;
    bool holds = true, caveat = false;
    if (!std::isnan(sse_unc)) {
      parts.push_back("Controller model's masses and inertias off by up to " +
                      num(100 * model_error, "%.0f") + " %: steady-state error " +
                      errorText(sse_unc) + ".");
      holds = holds && sse_unc < 1e-4;
    }
    if (!std::isnan(rec)) {
      const AuditedRun* disturbed = first(runs, Kind::Fsmpid, disturbanceCase);
      const std::string surface = disturbed ? slidingSurfaceUnderDisturbance(*disturbed) : "";
      parts.push_back("Torque disturbance: error back under 1e-3 rad after " + num(rec) + " s." +
                      surface);
      holds = holds && std::isfinite(rec);
      caveat = surface.find("outside") != std::string::npos;
    }
    if (swept) {
      const RobustnessClaimsEvidence& e = *robustness;
      // Handled: every drawn plant's run finishes and settles, and none is much worse than the
      // typical one (IAE within 10 % of the median). The error at the end of the sweep's short
      // horizon is cited, not judged: it is still falling there.
      holds = holds && e.fsmpid_ok == e.runs && e.fsmpid_settled == e.runs &&
              e.fsmpid_iae_max <= 1.1 * e.fsmpid_iae_median;
      parts.push_back("Over " + std::to_string(e.runs) +
                      " plants whose masses, inertias and lengths are drawn within \u00b1" +
                      num(100 * e.spread, "%.0f") + " % of the model (" + e.sweep_case + ", " +
                      num(e.sweep_duration) + " s): fsmpid finished " +
                      std::to_string(e.fsmpid_ok) + " of " + std::to_string(e.runs) +
                      ", settled in " + std::to_string(e.fsmpid_settled) +
                      (e.fsmpid_ok > 0 ? ", largest error over the last 10 % of the run " +
                                             errorText(e.fsmpid_worst_sse) + ", IAE median " +
                                             num(e.fsmpid_iae_median) + " rad s (largest " +
                                             num(e.fsmpid_iae_max) + ")" +
                                             (std::isnan(e.smpid_iae_median)
                                                  ? std::string()
                                                  : ", smpid's median " + num(e.smpid_iae_median))
                                       : std::string()) +
                      ".");
    }
    std::string evidence;
    for (const auto& p : parts) evidence += (evidence.empty() ? "" : " ") + p;
    claims.push_back(
        {"Section 1: parametric uncertainties of the model and disturbances are handled entirely.",
         evidence, holds ? (caveat ? V::HoldsWithCaveat : V::Holds) : V::DoesNotHold});
  }

  const auto share = runMetric(&sim::RunMetrics::dV_rising_share);
  const double dv = worst(runs, Kind::Fsmpid, disturbanceCase, share);
  const double dvs = worst(runs, Kind::Fsmpid, exactStepCase, share);
  if (measured({dv, dvs})) {
    const bool rises = dv > 0 || dvs > 0;
    claims.push_back(
        {"Eqs. (26)-(31), (44): V = 1/2 S^T S is a Lyapunov function, dV/dt <= -mu sum |S_i| <= 0.",
         "Share of the time outside the boundary layer during which V rises (dV/dt above 1e-6 of "
         "its largest value per second): step case " +
             num(dvs) + ", disturbance case " + num(dv) + "." +
             (rises ? " Eq. (29) holds a sign-indefinite -S^T M^-1 C S, so V is not a Lyapunov "
                      "function in general; V_M = 1/2 s^T M* s is (fixed gains, exact model)."
                    : " V did not increase outside the boundary layer in these runs."),
         rises ? V::DoesNotHold : V::HoldsWithCaveat});
  }

  const auto chattering = runValue(&sim::RunMetrics::chattering);
  const double ch_f = worst(runs, Kind::Fsmpid, exactStepCase, chattering);
  const double ch_s = worst(runs, Kind::Smpid, exactStepCase, chattering);
  const double os_s = worst(runs, Kind::Smpid, stepCase, os_of);
  if (robustness && !robustness->comparisons.empty())
    claims.push_back(fuzzyTuningClaim(*robustness));
  else if (measured({os, os_s, ch_f, ch_s}))
    claims.push_back(
        {"Section 4: fuzzy tuning of the PID-like surface avoids the oscillation of high fixed "
         "gains and gives a smoother response.",
         "Step case: overshoot fsmpid " + num(os, "%.1f") + " % vs fixed-gain smpid " +
             num(os_s, "%.1f") + " %; torque total variation fsmpid " + num(ch_f) + " vs smpid " +
             num(ch_s) + " N m.",
         os < os_s ? (ch_f <= ch_s ? V::Holds : V::HoldsWithCaveat) : V::DoesNotHold});

  const double sse_lit = worst(runs, Kind::FsmpidLiteral, anyCase, sse_of);
  if (measured({sse_lit}))
    claims.push_back(
        {"Section 5: the printed parameters lambda_1 = lambda_3 = 1e-6, lambda_2 = I work.",
         "fsmpid-literal (printed lambdas and sign): steady-state error " + errorText(sse_lit) +
             "; its sigma_r is not consistent with S, so Eqs. (16)-(17) do not hold for it.",
         sse_lit < 1e-4 ? V::HoldsWithCaveat : V::DoesNotHold});
  return claims;
}

}  // namespace spacearm::study
