// The claims and the rules that give each its verdict from the measured numbers.
#include "study/Claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "base/JoinedText.h"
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

// "Zero error": a steady-state error well under this (docs/readings.md).
constexpr double kZeroError = 1e-4;  // rad
// Dynamic equivalence: the open-loop trajectories agree to this (docs/readings.md).
constexpr double kEquivalent = 1e-8;  // rad
// A step response overshooting by more than this is the zero-error claim's caveat.
constexpr double kOvershootCaveat = 5;  // %
// Handled by the sweep: no drawn plant's IAE above this multiple of the median (10 % over).
constexpr double kSweepIaeSpread = 1.1;

std::string errorText(double x) {
  return x < kErrorFloor ? std::string("below 1e-6 rad") : num(x) + " rad";
}

using Kind = control::ControllerKind;
using RunFilter = std::function<bool(const AuditedRun&)>;
using Runs = std::vector<AuditedRun>;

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
double worst(const Runs& runs, control::ControllerKind controller, const RunFilter& filter,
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
const auto kSteadyStateError = jointMetric(&sim::JointMetrics::steady_state_error_tail);
const auto kOvershoot = jointMetric(&sim::JointMetrics::overshoot_pct);

const AuditedRun* first(const Runs& runs, control::ControllerKind controller,
                        const RunFilter& filter) {
  for (const auto& r : runs)
    if (r.controller == controller && filter(r)) return &r;
  return nullptr;
}

bool measured(std::initializer_list<double> xs) {
  return std::none_of(xs.begin(), xs.end(), [](double x) { return std::isnan(x); });
}

Verdict verdictOf(bool holds, bool caveat) {
  return holds ? (caveat ? Verdict::HoldsWithCaveat : Verdict::Holds) : Verdict::DoesNotHold;
}

// Section 2: the DEM's open-loop trajectories against the manipulator's.
std::optional<Claim> equivalenceClaim(const ModelClaimsEvidence& model) {
  if (!model.equivalence_max_dq) return std::nullopt;
  const double dq = *model.equivalence_max_dq;
  return Claim{
      "Section 2: the DEM is dynamically equivalent to the free-floating manipulator: same "
      "torques and initial conditions give the same joint trajectories.",
      "Open loop, 20 s: largest joint-angle difference " + num(dq) + " rad, end effector " +
          num(model.equivalence_max_dee.value_or(NAN)) +
          " m (Simbody's dynamics under DOP853, both plants integrated separately).",
      verdictOf(dq < kEquivalent, false)};
}

// The abstract's zero error: fsmpid's worst steady-state error over every case, and its worst
// step overshoot (the caveat).
struct ZeroErrorFacts {
  double sse = NAN, overshoot = NAN;
  bool overshoots() const { return overshoot > kOvershootCaveat; }
  Verdict verdict() const { return verdictOf(sse < kZeroError, overshoots()); }
};

ZeroErrorFacts zeroErrorFacts(const Runs& runs) {
  return {worst(runs, Kind::Fsmpid, anyCase, kSteadyStateError),
          worst(runs, Kind::Fsmpid, stepCase, kOvershoot)};
}

std::optional<Claim> zeroErrorClaim(const ZeroErrorFacts& f) {
  if (!measured({f.sse, f.overshoot})) return std::nullopt;
  return Claim{
      "Abstract, Section 6: fuzzy sliding-mode-PID control gives tracking with zero error.",
      "fsmpid, every case: steady-state error (max |e| over the last 10 % of the time since the "
      "last reference change) " +
          errorText(f.sse) +
          (f.overshoots()
               ? "; but the step response overshoots by up to " + num(f.overshoot, "%.1f") +
                     " % (with no gravity or friction the integral of K_I e over a "
                     "step must vanish)."
               : "; step-response overshoot at most " + num(f.overshoot, "%.1f") + " %."),
      f.verdict()};
}

// The sliding surface at the end of a disturbance run, on its first disturbed joint: with
// k1 S + k2 sat(S/delta) = -d at rest, S settles outside the boundary layer when |d| > k2.
struct SurfaceAtEnd {
  std::size_t joint = 0;
  double S = 0, d = 0, delta = 0, k1 = 0, k2 = 0;
  bool inside() const { return std::abs(S) <= delta; }
  double predicted() const { return -(d - std::copysign(k2, d)) / k1; }
};

std::optional<SurfaceAtEnd> surfaceAtEnd(const AuditedRun& r) {
  for (std::size_t j = 0; j < r.final_S.size() && j < r.disturbance.size(); ++j)
    if (r.disturbance[j] != 0)
      return SurfaceAtEnd{j, r.final_S[j], r.disturbance[j], r.delta, r.k1, r.k2};
  return std::nullopt;
}

std::string surfaceSentence(const SurfaceAtEnd& s) {
  const std::string joint = model::jointLabel(s.joint);
  if (s.inside())
    return " S" + joint + " ends inside the boundary layer (" + num(s.S) +
           ", delta = " + num(s.delta) + "): the sliding mode holds under the disturbance.";
  return " S" + joint + " ends at " + num(s.S) +
         ", outside the boundary layer (delta = " + num(s.delta) +
         "), where k1 S + k2 = -d gives -(" + num(s.d) + " - " + num(s.k2) + ")/" + num(s.k1) +
         " = " + num(s.predicted()) +
         ": the sliding term alone does not reject the disturbance; the error returns to zero "
         "through the integral term.";
}

// Section 1's claim rests on each part of the evidence the report has: an uncertain model, a
// disturbance, the sweep; it holds when every part does.
struct UncertainModelFacts {
  double sse = NAN, model_error = 0;
  bool holds() const { return sse < kZeroError; }
};
struct DisturbanceFacts {
  double recovery = NAN;                // s; infinite: never recovered
  std::optional<SurfaceAtEnd> surface;  // of the first disturbance run
  bool holds() const { return std::isfinite(recovery); }
  bool caveat() const { return surface && !surface->inside(); }
};
// Handled: every drawn plant's run finishes and settles, and none is much worse than the typical
// one. The error at the end of the sweep's short horizon is cited, not judged: it is still
// falling there.
bool sweepHandled(const RobustnessClaimsEvidence& e) {
  return e.fsmpid_ok == e.runs && e.fsmpid_settled == e.runs &&
         e.fsmpid_iae_max <= kSweepIaeSpread * e.fsmpid_iae_median;
}
struct UncertaintyFacts {
  std::optional<UncertainModelFacts> model;
  std::optional<DisturbanceFacts> disturbance;
  const RobustnessClaimsEvidence* sweep = nullptr;
  bool any() const { return model || disturbance || sweep; }
  Verdict verdict() const {
    const bool holds = (!model || model->holds()) && (!disturbance || disturbance->holds()) &&
                       (!sweep || sweepHandled(*sweep));
    return verdictOf(holds, disturbance && disturbance->caveat());
  }
};

UncertaintyFacts uncertaintyFacts(const Runs& runs,
                                  const std::optional<RobustnessClaimsEvidence>& robustness) {
  UncertaintyFacts f;
  if (const double sse = worst(runs, Kind::Fsmpid, uncertainCase, kSteadyStateError);
      !std::isnan(sse)) {
    f.model = UncertainModelFacts{sse, 0};
    for (const auto& r : runs)
      if (r.controller == Kind::Fsmpid && uncertainCase(r))
        f.model->model_error = std::max(f.model->model_error, r.model_error);
  }
  if (const double rec =
          worst(runs, Kind::Fsmpid, disturbanceCase, runMetric(&sim::RunMetrics::recovery_time_s));
      !std::isnan(rec)) {
    const AuditedRun* disturbed = first(runs, Kind::Fsmpid, disturbanceCase);
    f.disturbance = DisturbanceFacts{rec, disturbed ? surfaceAtEnd(*disturbed) : std::nullopt};
  }
  if (robustness && robustness->runs > 0) f.sweep = &*robustness;
  return f;
}

std::string sweepSentence(const RobustnessClaimsEvidence& e) {
  return "Over " + std::to_string(e.runs) +
         " plants whose masses, inertias and lengths are drawn within \u00b1" +
         num(100 * e.spread, "%.0f") + " % of the model (" + e.sweep_case + ", " +
         num(e.sweep_duration) + " s): fsmpid finished " + std::to_string(e.fsmpid_ok) + " of " +
         std::to_string(e.runs) + ", settled in " + std::to_string(e.fsmpid_settled) +
         (e.fsmpid_ok > 0
              ? ", largest error over the last 10 % of the run " + errorText(e.fsmpid_worst_sse) +
                    ", IAE median " + num(e.fsmpid_iae_median) + " rad s (largest " +
                    num(e.fsmpid_iae_max) + ")" +
                    (std::isnan(e.smpid_iae_median) ? std::string()
                                                    : ", smpid's median " + num(e.smpid_iae_median))
              : std::string()) +
         ".";
}

std::optional<Claim> uncertaintyClaim(const UncertaintyFacts& f) {
  if (!f.any()) return std::nullopt;
  std::vector<std::string> parts;
  if (f.model)
    parts.push_back("Controller model's masses and inertias off by up to " +
                    num(100 * f.model->model_error, "%.0f") + " %: steady-state error " +
                    errorText(f.model->sse) + ".");
  if (f.disturbance)
    parts.push_back((std::isfinite(f.disturbance->recovery)
                         ? "Torque disturbance: error back under 1e-3 rad after " +
                               num(f.disturbance->recovery) + " s."
                         : std::string("Torque disturbance: the error never came back under "
                                       "1e-3 rad by the end of the run.")) +
                    (f.disturbance->surface ? surfaceSentence(*f.disturbance->surface) : ""));
  if (f.sweep) parts.push_back(sweepSentence(*f.sweep));
  return Claim{
      "Section 1: parametric uncertainties of the model and disturbances are handled entirely.",
      base::joined(parts, " "), f.verdict()};
}

// Eqs. (26)-(31), (44): the share of the time outside the boundary layer during which V rises,
// in the step and the disturbance case. Not rising is no proof: a caveat at best.
struct LyapunovFacts {
  double step = NAN, disturbance = NAN;
  bool rises() const { return disturbance > 0 || step > 0; }
  Verdict verdict() const { return rises() ? Verdict::DoesNotHold : Verdict::HoldsWithCaveat; }
};

std::optional<Claim> lyapunovClaim(const Runs& runs) {
  const auto share = runMetric(&sim::RunMetrics::dV_rising_share);
  const LyapunovFacts f{worst(runs, Kind::Fsmpid, exactStepCase, share),
                        worst(runs, Kind::Fsmpid, disturbanceCase, share)};
  if (!measured({f.disturbance, f.step})) return std::nullopt;
  return Claim{
      "Eqs. (26)-(31), (44): V = 1/2 S^T S is a Lyapunov function, dV/dt <= -mu sum |S_i| <= 0.",
      "Share of the time outside the boundary layer during which V rises (dV/dt above 1e-6 of its "
      "largest value per second): step case " +
          num(f.step) + ", disturbance case " + num(f.disturbance) + "." +
          (f.rises() ? " Eq. (29) holds a sign-indefinite -S^T M^-1 C S, so V is not a Lyapunov "
                       "function in general; V_M = 1/2 s^T M* s is (fixed gains, exact model)."
                     : " V did not increase outside the boundary layer in these runs."),
      f.verdict()};
}

const char* const kFuzzyTuningClaim =
    "Section 4: fuzzy tuning of the PID-like surface avoids the oscillation of high fixed gains "
    "and gives a smoother response.";

// Section 4's claim without the study: fsmpid against the fixed-gain smpid in the step case,
// on overshoot (the oscillation) and torque total variation (the smoothness).
struct StepTuningFacts {
  double overshoot = NAN, overshoot_smpid = NAN, chattering = NAN, chattering_smpid = NAN;
  Verdict verdict() const {
    return verdictOf(overshoot<overshoot_smpid, chattering> chattering_smpid);
  }
};

std::optional<Claim> stepTuningClaim(const Runs& runs, double fsmpid_overshoot) {
  const auto chattering = runValue(&sim::RunMetrics::chattering);
  const StepTuningFacts f{fsmpid_overshoot, worst(runs, Kind::Smpid, stepCase, kOvershoot),
                          worst(runs, Kind::Fsmpid, exactStepCase, chattering),
                          worst(runs, Kind::Smpid, exactStepCase, chattering)};
  if (!measured({f.overshoot, f.overshoot_smpid, f.chattering, f.chattering_smpid}))
    return std::nullopt;
  return Claim{kFuzzyTuningClaim,
               "Step case: overshoot fsmpid " + num(f.overshoot, "%.1f") +
                   " % vs fixed-gain smpid " + num(f.overshoot_smpid, "%.1f") +
                   " %; torque total variation fsmpid " + num(f.chattering) + " vs smpid " +
                   num(f.chattering_smpid) + " N m.",
               f.verdict()};
}

// Section 4's claim on the study's evidence: the oscillation (overshoot) and the smoothness
// (chattering) of fsmpid against the centre gains and against the best fixed gains the tuner
// found under fsmpid's own peak torque, in every tuned case; IAE cited beside them.
constexpr const char* kCitedKeys[] = {"overshoot_pct", "chattering", "iae"};
bool judged(const MetricComparison& m) {
  return std::string(m.metric.key) != "iae";
}
bool overCentre(const MetricComparison& m) {
  return m.beats == Beats::Both || m.beats == Beats::CentreOnly;
}
bool overTuned(const MetricComparison& m) {
  return m.beats == Beats::Both || m.beats == Beats::TunedOnly;
}

// One tuned case's comparisons on the cited metrics, in kCitedKeys' order (those it has).
struct TunedCase {
  std::string name;
  std::vector<const MetricComparison*> metrics;
  // fsmpid's overshoot below the centre gains' (false when the case has none to judge).
  bool overshoot_over_centre() const {
    for (const MetricComparison* m : metrics)
      if (std::string(m->metric.key) == "overshoot_pct") return overCentre(*m);
    return false;
  }
};

std::vector<TunedCase> tunedCases(const std::vector<MetricComparison>& comparisons) {
  std::vector<TunedCase> cases;
  for (const auto& c : comparisons)
    if (std::none_of(cases.begin(), cases.end(),
                     [&](const TunedCase& t) { return t.name == c.case_name; }))
      cases.push_back({c.case_name, {}});
  for (TunedCase& t : cases)
    for (const char* key : kCitedKeys) {
      // The last comparison of the key, should a case have it twice.
      const MetricComparison* m = nullptr;
      for (const auto& c : comparisons)
        if (c.case_name == t.name && std::string(c.metric.key) == key) m = &c;
      if (m) t.metrics.push_back(m);
    }
  return cases;
}

// The judged metrics, over every case, on which fsmpid does not beat the fixed gains `over`.
std::vector<std::string> notBeaten(const std::vector<TunedCase>& cases,
                                   bool (*over)(const MetricComparison&)) {
  std::vector<std::string> out;
  for (const TunedCase& t : cases)
    for (const MetricComparison* m : t.metrics)
      if (judged(*m) && !over(*m)) out.push_back(t.name + " " + m->metric.name);
  return out;
}

// Holds when fsmpid beats both fixed gains on every judged metric of every case; with a caveat
// when it beats the centre gains' overshoot in every case.
Verdict fuzzyTuningVerdict(const std::vector<TunedCase>& cases) {
  const bool both_all = notBeaten(cases, overCentre).empty() && notBeaten(cases, overTuned).empty();
  const bool centre_overshoot = std::all_of(
      cases.begin(), cases.end(), [](const TunedCase& t) { return t.overshoot_over_centre(); });
  return both_all           ? Verdict::Holds
         : centre_overshoot ? Verdict::HoldsWithCaveat
                            : Verdict::DoesNotHold;
}

std::string casesSentences(const std::vector<TunedCase>& cases) {
  std::string text;
  for (const TunedCase& t : cases)
    text += " " + t.name + ": " +
            base::joined(t.metrics, "; ",
                         [](const MetricComparison* m) {
                           return std::string(m->metric.name) + " " + num(m->fsmpid) + " vs " +
                                  num(m->centre) + " (centre) and " + num(m->tuned) + " (tuned)";
                         }) +
            ".";
  return text;
}

Claim fuzzyTuningClaim(const RobustnessClaimsEvidence& e) {
  const std::vector<TunedCase> cases = tunedCases(e.comparisons);
  const std::vector<std::string> lost_centre = notBeaten(cases, overCentre);
  const std::vector<std::string> lost = notBeaten(cases, overTuned);
  return {
      kFuzzyTuningClaim,
      "fsmpid against the same law with fixed gains: the centre of the gain ranges, and the "
      "gains tuned per case (least IAE with no joint's peak torque above fsmpid's; a budget of " +
          std::to_string(e.tune_evaluations) + " runs; see Robustness and tuning)." +
          casesSentences(cases) +
          (lost_centre.empty() ? std::string()
                               : " The centre gains match or beat fsmpid on: " +
                                     base::joined(lost_centre, ", ") + ".") +
          (lost.empty() ? std::string()
                        : " The tuned fixed gains match or beat fsmpid on: " +
                              base::joined(lost, ", ") + "."),
      fuzzyTuningVerdict(cases)};
}

// Section 5: the printed lambdas work only with a caveat, since their sigma_r is not S's.
std::optional<Claim> literalClaim(const Runs& runs) {
  const double sse = worst(runs, Kind::FsmpidLiteral, anyCase, kSteadyStateError);
  if (!measured({sse})) return std::nullopt;
  return Claim{"Section 5: the printed parameters lambda_1 = lambda_3 = 1e-6, lambda_2 = I work.",
               "fsmpid-literal (printed lambdas and sign): steady-state error " + errorText(sse) +
                   "; its sigma_r is not consistent with S, so Eqs. (16)-(17) do not hold for it.",
               sse < kZeroError ? Verdict::HoldsWithCaveat : Verdict::DoesNotHold};
}

// Reactionless motion: below this base angular rate (rad/s) the base is held, at the
// integration's accuracy (5e-11 rad/s on the trial arm's rns reach).
constexpr double kReactionless = 1e-6;
// The end effector reached its target: closer than this at the end (m).
constexpr double kReached = 1e-6;
// A motion worth the name: some joint travels farther than this (rad).
constexpr double kJointMotion = 0.5;

std::string taskRunText(const AuditedRun& r) {
  const sim::TaskMetrics& t = *r.metrics.task;
  return r.case_name + " (" + (*r.task_mode == control::TaskMode::Rns ? "rns" : "rmrc") +
         "): base rate at most " + num(t.base_rate_max) + " rad/s, base rotation at most " +
         num(r.metrics.base_rotation_max) + " rad, joint " +
         model::jointLabel(r.joint_travel_joint) + " travels " + num(r.joint_travel_max) +
         " rad, end-effector error at the end " + num(t.ee_error_final) + " m";
}

// Beyond the paper (Nenchev et al. 1999): joint rates in the reaction null space move the end
// effector to its target without turning the base; plain rmrc's runs, when there are any, show
// the rotation it avoids.
std::optional<Claim> reactionlessClaim(const Runs& runs) {
  std::vector<const AuditedRun*> rns, rmrc;
  for (const auto& r : runs)
    if (r.task_mode && r.metrics.task)
      (*r.task_mode == control::TaskMode::Rns ? rns : rmrc).push_back(&r);
  if (rns.empty()) return std::nullopt;
  bool holds = true;
  std::vector<std::string> parts;
  for (const AuditedRun* r : rns) {
    holds = holds && r->metrics.task->base_rate_max < kReactionless &&
            r->metrics.task->ee_error_final < kReached && r->joint_travel_max > kJointMotion;
    parts.push_back(taskRunText(*r));
  }
  for (const AuditedRun* r : rmrc) parts.push_back(taskRunText(*r));
  Claim c;
  c.claim =
      "Beyond the paper: joint rates in the reaction null space (Nenchev et al. 1999) move the "
      "end effector to its target with the base's angular velocity at zero.";
  c.evidence = base::joined(parts, "; ") + ". Holds when every rns run keeps the base rate below " +
               num(kReactionless) + " rad/s, ends within " + num(kReached) +
               " m of its target and turns a joint by more than " + num(kJointMotion) + " rad.";
  c.verdict = holds ? Verdict::Holds : Verdict::DoesNotHold;
  return c;
}

// The runs the claims are judged on: the paper's system's, when there are any.
Runs judgedRuns(const Runs& all_runs) {
  const bool paper = std::any_of(all_runs.begin(), all_runs.end(),
                                 [](const AuditedRun& r) { return r.paper_system; });
  Runs runs;
  for (const auto& r : all_runs)
    if (r.paper_system || !paper) runs.push_back(r);
  return runs;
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
  const Runs runs = judgedRuns(all_runs);
  const ZeroErrorFacts zero_error = zeroErrorFacts(runs);
  std::vector<Claim> claims;
  auto add = [&](std::optional<Claim> c) {
    if (c) claims.push_back(std::move(*c));
  };
  add(equivalenceClaim(model));
  add(zeroErrorClaim(zero_error));
  add(uncertaintyClaim(uncertaintyFacts(runs, robustness)));
  add(lyapunovClaim(runs));
  if (robustness && !robustness->comparisons.empty())
    add(fuzzyTuningClaim(*robustness));
  else
    add(stepTuningClaim(runs, zero_error.overshoot));
  add(literalClaim(runs));
  add(reactionlessClaim(all_runs));
  return claims;
}

}  // namespace spacearm::study
